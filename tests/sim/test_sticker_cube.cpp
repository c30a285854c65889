#include <gtest/gtest.h>

#include "kociemba_facelets.hpp"
#include "sim/sticker_cube.hpp"

namespace bimanip::sim {
namespace {

TEST(StickerCube, PlacesRoundTripAndMatchKociembaCorners) {
  for (int i = 0; i < kStickers; ++i) {
    const StickerPlace p = sticker_place(i);
    EXPECT_EQ(sticker_index(p.cubie, p.normal), i);
  }
  // U1 sits at the ULB corner, R1 at URF, D1 at DLF (Kociemba's layout).
  EXPECT_EQ(sticker_place(0).cubie, Eigen::Vector3i(-1, 1, 1));
  EXPECT_EQ(sticker_place(9).cubie, Eigen::Vector3i(1, -1, 1));
  EXPECT_EQ(sticker_place(27).cubie, Eigen::Vector3i(-1, -1, -1));
  EXPECT_THROW(sticker_place(54), std::invalid_argument);
  EXPECT_THROW(sticker_index(Eigen::Vector3i(0, 0, 0), Eigen::Vector3i(0, 0, 1)),
               std::invalid_argument);
}

TEST(StickerCube, EveryFaceTurnMatchesTheCubieModel) {
  for (int f = 0; f < cube::kFaces; ++f) {
    for (int q = 1; q <= 3; ++q) {
      StickerCube stickers;
      stickers.turn(static_cast<cube::Face>(f), q);
      cube::CubieCube c;
      cube::apply_face_turn(c, static_cast<cube::Face>(f), q);
      EXPECT_EQ(stickers.facelets(), test::kociemba_facelets(c)) << "face " << f << " x" << q;
    }
  }
}

TEST(StickerCube, ASequenceMatchesTheCubieModel) {
  StickerCube stickers;
  cube::CubieCube c;
  const cube::FaceTurn seq[] = {{cube::Face::R, 1}, {cube::Face::U, 3}, {cube::Face::F, 2},
                                {cube::Face::L, 1}, {cube::Face::D, 1}, {cube::Face::B, 3}};
  for (const auto& t : seq) {
    stickers.turn(t);
    cube::apply(c, t);
  }
  EXPECT_EQ(stickers.facelets(), test::kociemba_facelets(c));
  EXPECT_NE(stickers.facelets(), StickerCube().facelets());
}

}  // namespace
}  // namespace bimanip::sim
