#pragma once
// The cube as vision sees it: a black cube body with a 3x3 grid of stickers on each face.
//
// Cube frame F_o: origin at the cube's centre, x toward the R face, y toward B, z toward U
// (right-handed; F is -y, L is -x, D is -z). Each face is seen from outside as in the usual net:
// sticker (row, col) with row 0 at the top, col 0 at the left, facelet index face * 9 + row * 3 +
// col (URFDLB) — U with B at the top, the side faces with U at the top, D with F at the top.

#include <Eigen/Core>
#include <array>
#include <limits>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::vision {

namespace detail {
[[noreturn]] void throw_invalid_cube_edge(double edge_m);
}

// The cube's size: there is no default, the edge comes from the cell (robot::CellModel::
// cube_size_m, config/cell.yaml's cube.size) or, in tests, from the cube the test data shows.
class CubeGeometry {
 public:
  // The share of the pitch a (square) sticker covers, the rest being black body: 16 mm of the
  // 19 mm pitch on a standard 57 mm cube; the MuJoCo cube (src/sim/mjcf_generator.cpp) draws its
  // stickers 0.84 pitch wide too.
  static constexpr double kStickerShare = 0.84;

  // Throws std::invalid_argument naming edge_m unless it is finite and > 0 (metres).
  constexpr explicit CubeGeometry(double edge_m) : edge_(edge_m) {
    if (!(edge_m > 0.0 && edge_m <= std::numeric_limits<double>::max()))
      detail::throw_invalid_cube_edge(edge_m);
  }

  [[nodiscard]] constexpr double edge() const { return edge_; }         // m, side of the cube
  [[nodiscard]] constexpr double pitch() const { return edge_ / 3.0; }  // m, sticker to sticker
  [[nodiscard]] constexpr double sticker() const { return kStickerShare * pitch(); }  // m, side

 private:
  double edge_;
};

// A face's outward normal and its image-like axes seen from outside: `right` runs along a row
// (col increasing), `down` along a column (row increasing).
struct FaceFrame {
  Eigen::Vector3d normal, right, down;
};
const FaceFrame& face_frame(cube::Face face);

// Centre of sticker (row, col) of `face` in F_o.
Eigen::Vector3d sticker_centre(const CubeGeometry& g, cube::Face face, int row, int col);

// The four corners of a sticker in F_o, clockwise as seen from outside (top-left first).
std::array<Eigen::Vector3d, 4> sticker_corners(const CubeGeometry& g, cube::Face face, int row,
                                               int col);

}  // namespace bimanip::vision
