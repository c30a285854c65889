#include "bimanip/task/cube_orientation.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace bimanip::task {
namespace {

// Every signed permutation matrix with determinant +1, the identity first.
std::vector<Eigen::Matrix3d> make_orientations() {
  std::vector<Eigen::Matrix3d> all;
  const std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int col = 0; col < 3; ++col) R(p[col], col) = (signs >> col & 1) ? -1.0 : 1.0;
      if (R.determinant() > 0) all.push_back(R);
    }
  }
  return all;
}

const std::vector<Eigen::Matrix3d>& orientations() {
  static const std::vector<Eigen::Matrix3d> all = make_orientations();
  return all;
}

}  // namespace

Eigen::Vector3d face_normal(cube::Face face) {
  switch (face) {
    case cube::Face::U:
      return Eigen::Vector3d::UnitZ();
    case cube::Face::R:
      return Eigen::Vector3d::UnitX();
    case cube::Face::F:
      return -Eigen::Vector3d::UnitY();
    case cube::Face::D:
      return -Eigen::Vector3d::UnitZ();
    case cube::Face::L:
      return -Eigen::Vector3d::UnitX();
    case cube::Face::B:
      return Eigen::Vector3d::UnitY();
  }
  throw std::invalid_argument("face_normal: not a face");
}

cube::Face opposite(cube::Face face) {
  return static_cast<cube::Face>((static_cast<int>(face) + 3) % cube::kFaces);
}

cube::Face face_along(const Eigen::Vector3d& n) {
  for (int f = 0; f < cube::kFaces; ++f) {
    const auto face = static_cast<cube::Face>(f);
    if (face_normal(face).dot(n) > 0.9) return face;
  }
  throw std::invalid_argument("face_along: not a signed unit axis");
}

const Eigen::Matrix3d& orientation_matrix(int index) {
  return orientations().at(static_cast<std::size_t>(index));
}

int orientation_index(const Eigen::Matrix3d& R_world_cube) {
  const auto& all = orientations();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if ((all[i] - R_world_cube).cwiseAbs().maxCoeff() < 1e-6) return static_cast<int>(i);
  }
  throw std::invalid_argument("orientation_index: not one of the 24 cube orientations");
}

int rotated_orientation(int orientation, cube::Face face, int quarter_turns) {
  const Eigen::Matrix3d& R = orientation_matrix(orientation);
  const Eigen::Vector3d axis_world = R * face_normal(face);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(quarter_turns * M_PI / 2.0, axis_world).toRotationMatrix();
  return orientation_index(turn.array().round().matrix() * R);
}

}  // namespace bimanip::task
