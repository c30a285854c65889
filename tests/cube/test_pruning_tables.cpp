// The pruning tables are admissible and consistent heuristics: 0 exactly on the goal, never
// more than the length of a known solution, changing by at most one per move.

#include <gtest/gtest.h>

#include <bit>

#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/phase1_table.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"
#include "cube/table_cache.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

int phase1_distance_of(const SolverTables& t, const CubieCube& c) {
  return phase1_distance(t, twist(c), flip(c), slice(c));
}

// The phase-1 distance by brute force: iterative deepening over the coordinates, no table.
bool reaches_subgroup(const SolverTables& t, int tw, int fl, int sl, int togo, int last_face) {
  if (tw == 0 && fl == 0 && sl == 0) return true;
  if (togo == 0) return false;
  for (int m = 0; m < kMoves; ++m) {
    if (!allowed_after(move_face(m), last_face)) continue;
    if (reaches_subgroup(t, t.twist_move[tw * kMoves + m], t.flip_move[fl * kMoves + m],
                         t.slice_move[sl * kMoves + m], togo - 1, move_face(m)))
      return true;
  }
  return false;
}

TEST(PruningTables, SizesAndDepthsAreTheExpectedOnes) {
  const SolverTables& t = solver_tables();
  EXPECT_TRUE(t.consistent());
  EXPECT_LE(t.total_bytes(), 64U << 20);
  EXPECT_EQ(*std::max_element(t.corners.begin(), t.corners.end()),
            11);  // the corners' God's number
  // The breadth-first search reached every phase-1 entry.
  const std::size_t entries = std::size_t{kFlipSliceClasses} * kTwists;
  std::size_t unknown = 0;
  for (std::size_t w = 0; w < t.phase1.words.size(); ++w)
    unknown += static_cast<std::size_t>(std::popcount(t.phase1.matches(w, kUnknownResidue)));
  EXPECT_EQ(unknown, t.phase1.words.size() * 32 - entries);  // only the padding of the last word
}

TEST(PruningTables, Phase1DistanceIsExactOnShortScrambles) {
  const SolverTables& t = solver_tables();
  std::mt19937_64 rng(3);
  for (int len = 1; len <= 5; ++len) {
    for (int i = 0; i < 8; ++i) {
      const CubieCube c = test::apply_all(test::random_scramble(rng, len));
      const int d = phase1_distance_of(t, c);
      EXPECT_LE(d, len);
      EXPECT_TRUE(reaches_subgroup(t, twist(c), flip(c), slice(c), d, -1)) << len;
      if (d > 0) {
        EXPECT_FALSE(reaches_subgroup(t, twist(c), flip(c), slice(c), d - 1, -1)) << len;
      }
    }
  }
}

TEST(PruningTables, Phase1DistanceIsZeroExactlyInTheSubgroupAndConsistent) {
  const SolverTables& t = solver_tables();
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const CubieCube c = random_cube(rng);
    const int h = phase1_distance_of(t, c);
    EXPECT_GT(h, 0);
    EXPECT_LE(h, 12);  // phase 1's God's number
    for (int m = 0; m < kMoves; ++m) {
      const CubieCube n = c * move_cube(m);
      const int hn = phase1_distance_of(t, n);
      EXPECT_LE(std::abs(hn - h), 1);
      // What the search derives from the residue alone is the exact distance.
      EXPECT_EQ(next_distance(h, phase1_residue(t, twist(n), flip(n), slice(n))), hn);
    }
  }
  CubieCube h;
  for (int k = 0; k < 40; ++k) {
    h *= move_cube(kPhase2MoveList[rng() % kPhase2Moves]);
    EXPECT_EQ(phase1_distance_of(t, h), 0);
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
