#pragma once
// The cube as vision sees it: a black cube body with a 3x3 grid of stickers on each face.
//
// Cube frame F_o: origin at the cube's centre, x toward the R face, y toward B, z toward U
// (right-handed; F is -y, L is -x, D is -z). Each face is seen from outside as in the usual net:
// sticker (row, col) with row 0 at the top, col 0 at the left, facelet index face * 9 + row * 3 +
// col (URFDLB) — U with B at the top, the side faces with U at the top, D with F at the top.

#include <Eigen/Core>
#include <array>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::vision {

struct CubeGeometry {
  double edge = 0.057;     // m, side of the cube
  double sticker = 0.016;  // m, side of one (square) sticker; the rest of the 19 mm pitch is body
  [[nodiscard]] double pitch() const { return edge / 3.0; }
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
