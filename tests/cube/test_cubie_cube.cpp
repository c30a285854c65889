#include <gtest/gtest.h>

#include <random>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {
namespace {

const std::array<Face, kFaces> kAllFaces{Face::U, Face::R, Face::F, Face::D, Face::L, Face::B};

TEST(CubieCube, EveryFaceTurnHasOrderFour) {
  for (Face f : kAllFaces) {
    CubieCube c;
    for (int k = 1; k <= 4; ++k) {
      c *= face_turn(f);
      EXPECT_EQ(c.is_solved(), k == 4) << face_letter(f) << " x" << k;
    }
  }
}

TEST(CubieCube, QuarterTurnIsOddOnBothCornersAndEdges) {
  for (Face f : kAllFaces) {
    EXPECT_EQ(face_turn(f).corner_parity(), 1) << face_letter(f);
    EXPECT_EQ(face_turn(f).edge_parity(), 1) << face_letter(f);
  }
}

TEST(CubieCube, SexyMoveHasOrderSix) {
  // (R U R' U') has order 6: a classic check of the turn tables and of the product's order.
  CubieCube sexy;
  apply_face_turn(sexy, Face::R, 1);
  apply_face_turn(sexy, Face::U, 1);
  apply_face_turn(sexy, Face::R, 3);
  apply_face_turn(sexy, Face::U, 3);
  CubieCube c;
  for (int k = 1; k <= 6; ++k) {
    c *= sexy;
    EXPECT_EQ(c.is_solved(), k == 6) << k;
  }
}

TEST(CubieCube, InverseUndoesRandomSequences) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> face(0, 5), turns(1, 3);
  for (int trial = 0; trial < 100; ++trial) {
    CubieCube c;
    for (int m = 0; m < 25; ++m) apply_face_turn(c, static_cast<Face>(face(rng)), turns(rng));
    EXPECT_TRUE((c * c.inverse()).is_solved());
    EXPECT_TRUE((c.inverse() * c).is_solved());
    EXPECT_EQ(c.corner_parity(), c.edge_parity());
    int twist = 0, flip = 0;
    for (auto o : c.co) twist += o;
    for (auto o : c.eo) flip += o;
    EXPECT_EQ(twist % 3, 0);
    EXPECT_EQ(flip % 2, 0);
  }
}

TEST(CubieCube, RejectsInvalidTurnCount) {
  CubieCube c;
  EXPECT_THROW(apply_face_turn(c, Face::U, 0), std::invalid_argument);
  EXPECT_THROW(apply_face_turn(c, Face::U, 4), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::cube
