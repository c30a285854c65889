#include "bimanip/vision/cube_geometry.hpp"

#include <sstream>
#include <stdexcept>

namespace bimanip::vision {

void detail::throw_invalid_cube_edge(double edge_m) {
  std::ostringstream s;
  s << "CubeGeometry: the cube's edge must be a finite length > 0 m, not " << edge_m;
  throw std::invalid_argument(s.str());
}

const FaceFrame& face_frame(cube::Face face) {
  using V = Eigen::Vector3d;
  static const std::array<FaceFrame, 6> frames{{
      {V::UnitZ(), V::UnitX(), -V::UnitY()},    // U: B at the top
      {V::UnitX(), V::UnitY(), -V::UnitZ()},    // R
      {-V::UnitY(), V::UnitX(), -V::UnitZ()},   // F
      {-V::UnitZ(), V::UnitX(), V::UnitY()},    // D: F at the top
      {-V::UnitX(), -V::UnitY(), -V::UnitZ()},  // L
      {V::UnitY(), -V::UnitX(), -V::UnitZ()},   // B
  }};
  return frames.at(static_cast<std::size_t>(cube::face_ordinal(face)));
}

Eigen::Vector3d sticker_centre(const CubeGeometry& g, cube::Face face, int row, int col) {
  const FaceFrame& f = face_frame(face);
  return 0.5 * g.edge() * f.normal + (col - 1) * g.pitch() * f.right +
         (row - 1) * g.pitch() * f.down;
}

std::array<Eigen::Vector3d, 4> sticker_corners(const CubeGeometry& g, cube::Face face, int row,
                                               int col) {
  const FaceFrame& f = face_frame(face);
  const Eigen::Vector3d c = sticker_centre(g, face, row, col);
  const double h = 0.5 * g.sticker();
  return {c - h * f.right - h * f.down, c + h * f.right - h * f.down, c + h * f.right + h * f.down,
          c - h * f.right + h * f.down};
}

}  // namespace bimanip::vision
