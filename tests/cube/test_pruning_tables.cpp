// The pruning tables are admissible and consistent heuristics: 0 exactly on the goal, never
// more than the length of a known solution, changing by at most one per move.

#include <gtest/gtest.h>

#include "bimanip/cube/coordinates.hpp"
#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/solver_tables.hpp"
#include "bimanip/cube/symmetry.hpp"
#include "bimanip/cube/table_cache.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

int phase1_bound(const SolverTables& t, const CubieCube& c) {
  const int tw = twist(c), fl = flip(c), sl = slice(c);
  const int a = t.slice_twist[t.twist_classes.class_of(tw) * kSlices +
                              t.slice_conj[sl * kSyms + t.twist_classes.sym_of(tw)]];
  return std::max({a, int{t.flip_slice[fl * kSlices + sl]}, int{t.twist_flip[tw * kFlips + fl]}});
}

TEST(PruningTables, SizesAndDepthsAreTheExpectedOnes) {
  const SolverTables& t = solver_tables();
  EXPECT_TRUE(t.consistent());
  EXPECT_LE(t.total_bytes(), 64U << 20);
  EXPECT_EQ(*std::max_element(t.corners.begin(), t.corners.end()),
            11);  // the corners' God's number
  EXPECT_EQ(*std::max_element(t.flip_slice.begin(), t.flip_slice.end()), 9);
}

TEST(PruningTables, Phase1BoundIsZeroExactlyInTheSubgroupAndConsistent) {
  const SolverTables& t = solver_tables();
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const CubieCube c = random_cube(rng);
    const int h = phase1_bound(t, c);
    EXPECT_GT(h, 0);
    for (int m = 0; m < kMoves; ++m) EXPECT_LE(std::abs(phase1_bound(t, c * move_cube(m)) - h), 1);
  }
  CubieCube h;
  for (int k = 0; k < 40; ++k) {
    h *= move_cube(kPhase2MoveList[rng() % kPhase2Moves]);
    EXPECT_EQ(phase1_bound(t, h), 0);
  }
}

TEST(PruningTables, OptimalLowerBoundNeverExceedsAKnownSolution) {
  OptimalSolver optimal;
  std::mt19937_64 rng(9);
  for (int len = 0; len <= 16; ++len) {
    for (int i = 0; i < 20; ++i) {
      const CubieCube c = test::apply_all(test::random_scramble(rng, len));
      EXPECT_LE(optimal.lower_bound(c), len);
    }
  }
  EXPECT_EQ(optimal.lower_bound(CubieCube{}), 0);
}

}  // namespace
}  // namespace bimanip::cube
