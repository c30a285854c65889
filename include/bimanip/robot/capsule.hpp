#pragma once
// Capsules (a segment swept by a sphere): the collision model of the arm links and jaws.

#include <Eigen/Core>

namespace bimanip::robot {

struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// Shortest distance between segments [p0, p1] and [q0, q1] (exact, handles parallel and
// degenerate segments).
[[nodiscard]] double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

// Gap between the two capsules' surfaces: negative when they overlap.
[[nodiscard]] inline double clearance(const Capsule& x, const Capsule& y) {
  return segment_distance(x.a, x.b, y.a, y.b) - x.radius - y.radius;
}

}  // namespace bimanip::robot
