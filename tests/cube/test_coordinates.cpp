#include <gtest/gtest.h>

#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/solver_tables.hpp"
#include "cube/table_cache.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

using Getter = int (*)(const CubieCube&);
using Setter = void (*)(CubieCube&, int);

void expect_round_trip(const char* name, int size, Getter get, Setter set) {
  for (int v = 0; v < size; ++v) {
    CubieCube c;
    set(c, v);
    ASSERT_EQ(get(c), v) << name;
  }
}

TEST(Coordinates, EverySetterRoundTrips) {
  expect_round_trip("twist", kTwists, twist, set_twist);
  expect_round_trip("flip", kFlips, flip, set_flip);
  expect_round_trip("slice", kSlices, slice, set_slice);
  expect_round_trip("corner perm", kCornerPerms, corner_perm, set_corner_perm);
  expect_round_trip("ud edge perm", kUdEdgePerms, ud_edge_perm, set_ud_edge_perm);
  expect_round_trip("slice perm", kSlicePerms, slice_perm, set_slice_perm);
  expect_round_trip("corner comb", kCombs, corner_comb, set_corner_comb);
  expect_round_trip("ud edge comb", kCombs, ud_edge_comb, set_ud_edge_comb);
}

TEST(Coordinates, SolvedCubeIsZeroEverywhere) {
  const CubieCube c;
  EXPECT_EQ(twist(c) + flip(c) + slice(c) + corner_perm(c) + ud_edge_perm(c) + slice_perm(c), 0);
  EXPECT_EQ(corner_comb(c) + ud_edge_comb(c), 0);
}

TEST(Coordinates, OrientationSettersMakeLegalCubes) {
  for (int v : {1, 100, 2186}) {
    CubieCube c;
    set_twist(c, v);
    int sum = 0;
    for (auto o : c.co) sum += o;
    EXPECT_EQ(sum % 3, 0) << v;
  }
}

TEST(Coordinates, MoveTablesAgreeWithCubieMoves) {
  const SolverTables& t = solver_tables();
  std::mt19937_64 rng(7);
  for (int i = 0; i < 50; ++i) {
    const CubieCube c = random_cube(rng);
    for (int m = 0; m < kMoves; ++m) {
      const CubieCube n = c * move_cube(m);
      ASSERT_EQ(t.twist_move[twist(c) * kMoves + m], twist(n));
      ASSERT_EQ(t.flip_move[flip(c) * kMoves + m], flip(n));
      ASSERT_EQ(t.slice_move[slice(c) * kMoves + m], slice(n));
      ASSERT_EQ(t.corner_perm_move[corner_perm(c) * kMoves + m], corner_perm(n));
    }
  }
  // Phase-2 coordinates on cubes inside the subgroup.
  for (int i = 0; i < 50; ++i) {
    CubieCube c;
    for (int k = 0; k < 30; ++k) c *= move_cube(kPhase2MoveList[rng() % kPhase2Moves]);
    for (int p = 0; p < kPhase2Moves; ++p) {
      const CubieCube n = c * move_cube(kPhase2MoveList[p]);
      ASSERT_EQ(t.ud_edge_perm_move[ud_edge_perm(c) * kPhase2Moves + p], ud_edge_perm(n));
      ASSERT_EQ(t.slice_perm_move[slice_perm(c) * kPhase2Moves + p], slice_perm(n));
      ASSERT_EQ(t.corner_comb_move[corner_comb(c) * kPhase2Moves + p], corner_comb(n));
      ASSERT_EQ(t.ud_edge_comb_move[ud_edge_comb(c) * kPhase2Moves + p], ud_edge_comb(n));
    }
  }
}

TEST(Coordinates, MoveHelpersAreConsistent) {
  for (int m = 0; m < kMoves; ++m) {
    EXPECT_EQ(move_index(move_turn(m)), m);
    EXPECT_TRUE((move_cube(m) * move_cube(inverse_move(m))).is_solved()) << m;
  }
  for (int m : kPhase2MoveList) EXPECT_TRUE(is_phase2_move(m)) << m;
  int phase2 = 0;
  for (int m = 0; m < kMoves; ++m) phase2 += is_phase2_move(m) ? 1 : 0;
  EXPECT_EQ(phase2, kPhase2Moves);
}

}  // namespace
}  // namespace bimanip::cube
