#pragma once
// The 54 stickers of a 3x3x3 cube tracked geometrically: each sticker is a (cubie position,
// outward normal) pair on the integer grid {-1,0,1}^3, and a face turn rotates the stickers of
// its layer. This is what the simulated cube shows; it is independent of the cubie-level model
// in cube/ so that tests can check one against the other.
//
// Cube frame F_o: +x = R, +y = B, +z = U (so F = -y, L = -x, D = -z).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::sim {

inline constexpr int kStickers = 54;

// Position (cubie centre, in thirds of the cube size) and outward normal of facelet `index`
// in Kociemba's URFDLB order (U1..U9, R1..R9, ...), each face read as seen from outside.
struct StickerPlace {
  Eigen::Vector3i cubie;
  Eigen::Vector3i normal;
};
StickerPlace sticker_place(int index);
// The facelet index at a place; throws std::invalid_argument for a place that is no sticker.
int sticker_index(const Eigen::Vector3i& cubie, const Eigen::Vector3i& normal);
Eigen::Vector3i face_normal(cube::Face face);

class StickerCube {
 public:
  StickerCube();  // solved: each sticker shows the colour of its face

  // Clockwise quarter turns (as seen looking at the face), 1..3.
  void turn(cube::Face face, int quarter_turns);
  void turn(cube::FaceTurn t) { turn(t.face, t.quarter_turns); }

  [[nodiscard]] cube::Face colour(int index) const { return colour_[index]; }
  // The 54-character facelet string, each sticker written as its face letter.
  [[nodiscard]] std::string facelets() const;

 private:
  std::array<cube::Face, kStickers> colour_;
};

}  // namespace bimanip::sim
