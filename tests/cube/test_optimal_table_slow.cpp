// The refined phase-1 table builder (phase1_table.hpp): with no extra coordinate it makes the
// phase-1 table; with a two-value one its distances agree with a brute-force search, are
// consistent and at least the phase-1 distance. Slow (tables of 35 and 70 MB), so in
// test_cube_slow.

#include <gtest/gtest.h>

#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/phase1_table.hpp"
#include "cube/solver_tables.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

// Corner-permutation parity: two values, changed by quarter turns, kept by every symmetry.
Refinement parity_refinement() {
  Refinement r;
  r.size = 2;
  r.coordinate = [](const CubieCube& c) { return c.corner_parity(); };
  r.move = MoveTable(2 * kMoves);
  for (int e = 0; e < 2; ++e) {
    for (int m = 0; m < kMoves; ++m)
      r.move[e * kMoves + m] = static_cast<std::uint16_t>(move_power(m) == 2 ? e : 1 - e);
  }
  r.conj = MoveTable(2 * kSyms);
  for (int e = 0; e < 2; ++e) {
    for (int s = 0; s < kSyms; ++s) r.conj[e * kSyms + s] = static_cast<std::uint16_t>(e);
  }
  return r;
}

// The refined distance by brute force: iterative deepening over the coordinates, no table.
bool reaches(const SolverTables& t, const Refinement& r, int tw, int fl, int sl, int e, int togo,
             int last_face) {
  if (tw == 0 && fl == 0 && sl == 0 && e == r.solved) return true;
  if (togo == 0) return false;
  for (int m = 0; m < kMoves; ++m) {
    if (!allowed_after(move_face(m), last_face)) continue;
    if (reaches(t, r, t.twist_move[tw * kMoves + m], t.flip_move[fl * kMoves + m],
                t.slice_move[sl * kMoves + m], r.move[e * kMoves + m], togo - 1, move_face(m)))
      return true;
  }
  return false;
}

TEST(OptimalTable, TheRefinedBuilderWithNoExtraCoordinateMakesThePhase1Table) {
  const SolverTables& t = solver_tables();
  const Mod3Table built = build_refined_phase1_table(t, trivial_refinement());
  ASSERT_EQ(built.words.size(), t.phase1.words.size());
  EXPECT_TRUE(built.words == t.phase1.words);
}

TEST(OptimalTable, AParityRefinementHasTheBruteForceDistances) {
  const SolverTables& t = solver_tables();
  const Refinement r = parity_refinement();
  const Mod3Table table = build_refined_phase1_table(t, r);
  std::mt19937_64 rng(21);
  for (int len = 0; len <= 5; ++len) {
    for (int i = 0; i < 6; ++i) {
      const CubieCube c = test::apply_all(test::random_scramble(rng, len));
      const int tw = twist(c), fl = flip(c), sl = slice(c), e = r.coordinate(c);
      const int d = refined_distance(t, r, table, tw, fl, sl, e);
      EXPECT_LE(d, len);
      EXPECT_TRUE(reaches(t, r, tw, fl, sl, e, d, -1)) << len;
      if (d > 0) {
        EXPECT_FALSE(reaches(t, r, tw, fl, sl, e, d - 1, -1)) << len;
      }
    }
  }
  // Random states: consistent (one move changes the distance by at most one) and at least the
  // phase-1 distance.
  const Refinement none = trivial_refinement();
  for (int i = 0; i < 50; ++i) {
    const CubieCube c = random_cube(rng);
    const int d = refined_distance(t, r, table, twist(c), flip(c), slice(c), r.coordinate(c));
    EXPECT_GE(d, refined_distance(t, none, t.phase1, twist(c), flip(c), slice(c), 0));
    for (int m = 0; m < kMoves; ++m) {
      const CubieCube n = c * move_cube(m);
      const int dn = refined_distance(t, r, table, twist(n), flip(n), slice(n), r.coordinate(n));
      EXPECT_LE(std::abs(dn - d), 1);
    }
  }
}

}  // namespace
}  // namespace bimanip::cube
