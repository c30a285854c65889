// The optimal solver's search with an exact (4-bit) table, which probes the inverse cube too:
// run here on the smallest such table, the phase-1 coordinate with no extra one (140 M entries,
// 70 MB, built in seconds), so it is tested in CI although the large table (5 GB) never is.
// Label "heavy": release only (the build takes minutes under the sanitizers).

#include <gtest/gtest.h>

#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/optimal_table.hpp"
#include "cube/phase1_table.hpp"
#include "cube/solver_tables.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

const OptimalTable& exact_phase1_table() {
  static const OptimalTable table = build_optimal_table(solver_tables(), trivial_refinement());
  return table;
}

TEST(OptimalExactTable, HoldsThePhase1Distances) {
  const SolverTables& t = solver_tables();
  const OptimalTable& exact = exact_phase1_table();
  std::mt19937_64 rng(41);
  for (int i = 0; i < 2000; ++i) {
    const CubieCube c = random_cube(rng);
    const int tw = twist(c), fl = flip(c), sl = slice(c);
    ASSERT_EQ(exact.table.get(phase1_index(t, tw, fl, sl)), phase1_distance(t, tw, fl, sl)) << i;
  }
}

// The bound of a cube probes it and its inverse along three axes each (and the corners, whose
// distance is the inverse's): the same six probes as its inverse's bound, from the other side.
// The forward probes build the rotated cubes; the inverse ones read the coordinates off the
// inverse directly, so this checks those against the cubes.
TEST(OptimalExactTable, ACubeAndItsInverseHaveTheSameBound) {
  OptimalSolver with(solver_tables(), &exact_phase1_table());
  OptimalSolver without(solver_tables());
  std::mt19937_64 rng(43);
  int higher = 0;
  for (int i = 0; i < 300; ++i) {
    const CubieCube c = random_cube(rng);
    const int b = with.lower_bound(c);
    ASSERT_EQ(b, with.lower_bound(c.inverse())) << i;
    EXPECT_GE(b, without.lower_bound(c)) << i;
    higher += b > without.lower_bound(c) ? 1 : 0;
  }
  EXPECT_GT(higher, 0);  // the inverse probes add something
}

TEST(OptimalExactTable, GivesTheSameOptimalLengthsAsTheMod3Search) {
  OptimalSolver with(solver_tables(), &exact_phase1_table());
  OptimalSolver without(solver_tables());
  SolveOptions o;
  o.optimal = true;
  o.time_limit_ms = 120000;
  std::mt19937_64 rng(47);
  SolveOptions threads = o;
  threads.threads = 2;
  for (int len : {1, 2, 5, 8, 10, 11, 12, 12, 13, 14}) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    const Solution a = with.solve(c, o);
    const Solution b = without.solve(c, o);
    EXPECT_TRUE(solves(c, a.turns)) << len;
    EXPECT_EQ(a.turns.size(), b.turns.size()) << len;
    EXPECT_LE(with.lower_bound(c), static_cast<int>(a.turns.size())) << len;
    EXPECT_EQ(with.solve(c, threads).turns, a.turns) << len;  // the same answer on two threads
  }
}

}  // namespace
}  // namespace bimanip::cube
