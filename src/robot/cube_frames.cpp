#include "bimanip/robot/cube_frames.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace bimanip::robot {

Eigen::Vector3d face_normal(Face face) {
  switch (face) {
    case Face::U:
      return Eigen::Vector3d::UnitZ();
    case Face::R:
      return Eigen::Vector3d::UnitX();
    case Face::F:
      return -Eigen::Vector3d::UnitY();
    case Face::D:
      return -Eigen::Vector3d::UnitZ();
    case Face::L:
      return -Eigen::Vector3d::UnitX();
    case Face::B:
      return Eigen::Vector3d::UnitY();
  }
  return Eigen::Vector3d::Zero();
}

Face opposite(Face face) { return static_cast<Face>((static_cast<int>(face) + 3) % 6); }

Face face_along(const Eigen::Vector3d& direction_in_cube) {
  Face best = Face::U;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (Face f : kAllFaces) {
    const double d = face_normal(f).dot(direction_in_cube);
    if (d > best_dot) {
      best_dot = d;
      best = f;
    }
  }
  return best;
}

Eigen::Matrix3d rotation(const Eigen::Vector3d& u, double phi) {
  return Eigen::AngleAxisd(phi, u.normalized()).toRotationMatrix();
}

double face_turn_angle(int quarter_turns, bool prefer_positive) {
  const int q = ((quarter_turns % 4) + 4) % 4;  // 0..3 clockwise quarter turns
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  switch (q) {
    case 1:
      return -kHalfPi;
    case 2:
      return prefer_positive ? std::numbers::pi : -std::numbers::pi;
    case 3:
      return kHalfPi;
    default:
      return 0.0;
  }
}

Eigen::Matrix3d face_turn_rotation(Face face, int quarter_turns) {
  // Exact quarter-turn matrices, so that composing turns stays on the 24 orientations.
  Eigen::Matrix3d R = rotation(face_normal(face), face_turn_angle(quarter_turns));
  return R.array().round().matrix();
}

const std::array<Eigen::Matrix3d, 24>& cube_orientations() {
  static const std::array<Eigen::Matrix3d, 24> all = [] {
    // Signed permutation matrices with determinant +1, identity first.
    std::array<Eigen::Matrix3d, 24> out;
    out[0] = Eigen::Matrix3d::Identity();
    int n = 1;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms) {
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
        for (int c = 0; c < 3; ++c) R(p[c], c) = (signs >> c & 1) ? -1.0 : 1.0;
        if (R.determinant() < 0.0 || R.isIdentity()) continue;
        out[std::size_t(n++)] = R;
      }
    }
    return out;
  }();
  return all;
}

int orientation_index(const Eigen::Matrix3d& R, double tolerance) {
  const auto& all = cube_orientations();
  for (int i = 0; i < 24; ++i)
    if ((all[std::size_t(i)] - R).cwiseAbs().maxCoeff() <= tolerance) return i;
  return -1;
}

int nearest_orientation(const Eigen::Matrix3d& R) {
  const auto& all = cube_orientations();
  int best = 0;
  double best_trace = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 24; ++i) {
    // trace(A^T R) = 1 + 2 cos(angle between them): largest = nearest.
    const double t = (all[std::size_t(i)].transpose() * R).trace();
    if (t > best_trace) {
      best_trace = t;
      best = i;
    }
  }
  return best;
}

}  // namespace bimanip::robot
