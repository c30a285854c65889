#include "bimanip/control/cartesian_trajectory.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace bimanip::control {

CartesianTrajectory::CartesianTrajectory(const Eigen::Isometry3d& start,
                                         const Eigen::Isometry3d& goal,
                                         const CartesianLimits& limits)
    : start_(start), goal_(goal) {
  if (!start.matrix().allFinite() || !goal.matrix().allFinite()) {
    throw std::invalid_argument("cartesian trajectory: start or goal pose is not finite");
  }
  if (!(limits.max_linear_velocity > 0) || !(limits.max_linear_acceleration > 0) ||
      !(limits.max_angular_velocity > 0) || !(limits.max_angular_acceleration > 0)) {
    throw std::invalid_argument("cartesian trajectory: every limit must be > 0");
  }
  delta_ = goal.translation() - start.translation();
  rotation_ = Eigen::AngleAxisd(goal.rotation() * start.rotation().transpose());
  const double length = delta_.norm();
  const double angle = std::abs(rotation_.angle());
  // Limits on ds/dt and d2s/dt2 so that both the linear and the angular motion stay in bounds.
  const double inf = std::numeric_limits<double>::infinity();
  const double v = std::min(length > 0 ? limits.max_linear_velocity / length : inf,
                            angle > 0 ? limits.max_angular_velocity / angle : inf);
  const double a = std::min(length > 0 ? limits.max_linear_acceleration / length : inf,
                            angle > 0 ? limits.max_angular_acceleration / angle : inf);
  profile_ = std::isfinite(v) ? TrapezoidalProfile(1.0, v, a) : TrapezoidalProfile(0.0, 1.0, 1.0);
}

CartesianSample CartesianTrajectory::sample(double t) const {
  const ProfileSample s = profile_.sample(t);
  const double u = profile_.distance() > 0 ? s.s : 1.0;
  CartesianSample out;
  out.pose.linear() =
      Eigen::AngleAxisd(rotation_.angle() * u, rotation_.axis()).toRotationMatrix() *
      start_.rotation();
  out.pose.translation() = start_.translation() + u * delta_;
  out.linear_velocity = s.v * delta_;
  out.angular_velocity = s.v * rotation_.angle() * rotation_.axis();
  if (t >= duration()) out.pose = goal_;
  return out;
}

}  // namespace bimanip::control
