#include "bimanip/control/pose_servo.hpp"

namespace bimanip::control {
namespace {

// `want` within `max_norm`, reached from `now` by at most `max_step` of change.
Eigen::Vector3d limited(const Eigen::Vector3d& now, Eigen::Vector3d want, double max_norm,
                        double max_step) {
  if (want.norm() > max_norm) want *= max_norm / want.norm();
  const Eigen::Vector3d change = want - now;
  return change.norm() <= max_step ? want
                                   : Eigen::Vector3d(now + change * (max_step / change.norm()));
}

}  // namespace

PoseServo::PoseServo(const Eigen::Isometry3d& start, const PoseServoGains& gains)
    : gains_(gains), ref_(start), goal_(start) {}

Eigen::Vector3d PoseServo::theta_u() const {
  const Eigen::AngleAxisd aa(goal_.linear() * ref_.linear().transpose());
  return aa.angle() * aa.axis();
}

double PoseServo::error_m() const { return (goal_.translation() - ref_.translation()).norm(); }
double PoseServo::error_rad() const { return theta_u().norm(); }

CartesianSample PoseServo::step(double dt) {
  const CartesianLimits& l = gains_.limits;
  const double k = gains_.gain_per_s;
  v_ = limited(v_, k * (goal_.translation() - ref_.translation()), l.max_linear_velocity,
               l.max_linear_acceleration * dt);
  w_ = limited(w_, k * theta_u(), l.max_angular_velocity, l.max_angular_acceleration * dt);
  ref_.translation() += v_ * dt;
  if (w_.norm() > 0)
    ref_.linear() = Eigen::AngleAxisd(w_.norm() * dt, w_.normalized()) * ref_.linear();
  return {ref_, v_, w_};
}

}  // namespace bimanip::control
