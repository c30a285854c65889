// Stickers as (position, normal) pairs: a face turn is a rotation of the integer grid, so the
// colours shown follow from geometry alone, without the cubie tables of cube/.
#include "sim/sticker_cube.hpp"

#include <stdexcept>
#include <string>

namespace bimanip::sim {
namespace {

using Eigen::Vector3i;

// Each face's facelets are read row by row as seen from outside: `origin` is facelet 1's cubie,
// `right` and `down` the grid steps along a row and down a column (Kociemba's layout).
struct FaceLayout {
  Vector3i normal, origin, right, down;
};

const std::array<FaceLayout, cube::kFaces>& layouts() {
  static const std::array<FaceLayout, cube::kFaces> table{{
      {{0, 0, 1}, {-1, 1, 1}, {1, 0, 0}, {0, -1, 0}},    // U: B at the top
      {{1, 0, 0}, {1, -1, 1}, {0, 1, 0}, {0, 0, -1}},    // R: F on the left
      {{0, -1, 0}, {-1, -1, 1}, {1, 0, 0}, {0, 0, -1}},  // F: L on the left
      {{0, 0, -1}, {-1, -1, -1}, {1, 0, 0}, {0, 1, 0}},  // D: F at the top
      {{-1, 0, 0}, {-1, 1, 1}, {0, -1, 0}, {0, 0, -1}},  // L: B on the left
      {{0, 1, 0}, {1, 1, 1}, {-1, 0, 0}, {0, 0, -1}},    // B: R on the left
  }};
  return table;
}

// Rotation by -90 degrees (clockwise seen from outside) about the unit grid axis n.
Vector3i rotate_clockwise(const Vector3i& v, const Vector3i& n) {
  return -n.cross(v) + n * n.dot(v);
}

}  // namespace

Eigen::Vector3i face_normal(cube::Face face) { return layouts()[static_cast<int>(face)].normal; }

StickerPlace sticker_place(int index) {
  if (index < 0 || index >= kStickers) {
    throw std::invalid_argument("sticker index " + std::to_string(index) + " is not in 0..53");
  }
  const FaceLayout& f = layouts()[index / 9];
  const int row = (index % 9) / 3;
  const int col = index % 3;
  return {f.origin + col * f.right + row * f.down, f.normal};
}

int sticker_index(const Eigen::Vector3i& cubie, const Eigen::Vector3i& normal) {
  for (int face = 0; face < cube::kFaces; ++face) {
    const FaceLayout& f = layouts()[face];
    if (f.normal != normal) continue;
    const Vector3i d = cubie - f.origin;
    const int col = d.dot(f.right);
    const int row = d.dot(f.down);
    if (col >= 0 && col < 3 && row >= 0 && row < 3 &&
        f.origin + col * f.right + row * f.down == cubie) {
      return face * 9 + row * 3 + col;
    }
  }
  throw std::invalid_argument("no sticker at that cubie position and normal");
}

StickerCube::StickerCube() {
  for (int i = 0; i < kStickers; ++i) colour_[i] = static_cast<cube::Face>(i / 9);
}

void StickerCube::turn(cube::Face face, int quarter_turns) {
  if (quarter_turns < 1 || quarter_turns > 3) {
    throw std::invalid_argument("a face turn has 1..3 quarter turns, got " +
                                std::to_string(quarter_turns));
  }
  const Vector3i n = face_normal(face);
  for (int q = 0; q < quarter_turns; ++q) {
    std::array<cube::Face, kStickers> next = colour_;
    for (int i = 0; i < kStickers; ++i) {
      const StickerPlace p = sticker_place(i);
      if (p.cubie.dot(n) != 1) continue;  // not in the turning layer
      next[sticker_index(rotate_clockwise(p.cubie, n), rotate_clockwise(p.normal, n))] = colour_[i];
    }
    colour_ = next;
  }
}

std::string StickerCube::facelets() const {
  std::string s(kStickers, '?');
  for (int i = 0; i < kStickers; ++i) s[i] = cube::face_letter(colour_[i]);
  return s;
}

}  // namespace bimanip::sim
