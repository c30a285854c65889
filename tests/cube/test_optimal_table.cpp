// The optimal solver's large table: its index is the same for a cube and all its symmetry
// conjugates (so one entry serves them all), and where the table was built, it gives the same
// optimal lengths as the phase-1 table. (The builder: test_optimal_table_slow.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/optimal_table.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

TEST(OptimalTable, ACubeAndItsConjugatesShareTheirCornerCombinationEntry) {
  const SolverTables& t = solver_tables();
  const Refinement r = corner_comb_refinement(t);
  for (int m = 0; m < kMoves; ++m) {
    for (int e = 0; e < kCombs; ++e) {
      CubieCube c;
      set_corner_comb(c, e);
      EXPECT_EQ(r.move[e * kMoves + m], corner_comb(c * move_cube(m)));
    }
  }
  // A class fixed by some symmetries has several entries for one state (its twins): the
  // conjugate's entry must be one of them.
  auto twins = [&](std::size_t index) {
    const std::size_t row = index / kCombs;
    const auto cls = static_cast<unsigned>(row / kTwists);
    const int tw = static_cast<int>(row % kTwists);
    const int e = static_cast<int>(index % kCombs);
    std::vector<std::size_t> all;
    for (int s = 0; s < kSyms; ++s) {
      if ((t.flip_slice_classes.stabilizer[cls] >> s & 1U) == 0) continue;
      all.push_back((std::size_t{cls} * kTwists + t.twist_conj[tw * kSyms + s]) * kCombs +
                    r.conj[e * kSyms + s]);
    }
    return all;
  };
  std::mt19937_64 rng(4);
  int with_twins = 0;
  for (int i = 0; i < 300; ++i) {
    const CubieCube c = random_cube(rng);
    const std::size_t index = refined_index(t, r, twist(c), flip(c), slice(c), corner_comb(c));
    const std::vector<std::size_t> same = twins(index);
    with_twins += same.size() > 1 ? 1 : 0;
    for (int s = 0; s < kSyms; ++s) {
      const CubieCube d = conjugate(c, s);
      const std::size_t di = refined_index(t, r, twist(d), flip(d), slice(d), corner_comb(d));
      EXPECT_NE(std::find(same.begin(), same.end(), di), same.end()) << i << " " << s;
    }
  }
  EXPECT_LT(with_twins, 30);  // rare: most entries stand for one state
}

// Only where the large table was built (`bimanip solve --optimal-table build`): it is never
// built by the tests (minutes, 2.5 GB).
TEST(OptimalTable, TheLargeTableGivesTheSameOptimalLengths) {
  if (!std::filesystem::exists(optimal_table_file())) GTEST_SKIP() << "no large table file";
  const OptimalTable* large = optimal_table(OptimalTableUse::IfCached);
  ASSERT_NE(large, nullptr);
  OptimalSolver with(solver_tables(), large);
  OptimalSolver without(solver_tables());
  SolveOptions o;
  o.optimal = true;
  o.time_limit_ms = 120000;
  std::mt19937_64 rng(31);
  for (int len : {8, 10, 12, 13}) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    const Solution a = with.solve(c, o);
    EXPECT_TRUE(solves(c, a.turns));
    EXPECT_EQ(a.turns.size(), without.solve(c, o).turns.size()) << len;
    EXPECT_LE(with.lower_bound(c), static_cast<int>(a.turns.size()));
  }
}

}  // namespace
}  // namespace bimanip::cube
