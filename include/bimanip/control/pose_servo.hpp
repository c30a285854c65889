#pragma once
// The control law of a position-based visual servo (PBVS, Chaumette and Hutchinson's "visual servo
// control I", eq. 17-18 on the pose): the tool's reference moves towards a goal that the camera
// updates, its error in translation and in theta-u decreasing exponentially (twist = gain *
// error), the twist held within the Cartesian velocity limits and changed within the acceleration
// limits, so that a goal that jumps with a new image never jolts the arm.

#include <Eigen/Geometry>

#include "bimanip/control/cartesian_trajectory.hpp"

namespace bimanip::control {

struct PoseServoGains {
  double gain_per_s = 4.0;  // lambda: the error's exponential rate (1/e in 0.25 s)
  CartesianLimits limits{0.1, 0.5, 0.5, 2.0};
};

class PoseServo {
 public:
  PoseServo() = default;
  PoseServo(const Eigen::Isometry3d& start, const PoseServoGains& gains);

  void set_goal(const Eigen::Isometry3d& goal) { goal_ = goal; }
  [[nodiscard]] const Eigen::Isometry3d& goal() const { return goal_; }
  // One servo period: the reference after it, with its twist (in the poses' frame).
  CartesianSample step(double dt);

  // The error now: translation (m) and the theta-u rotation's angle (rad); the twist's speeds.
  [[nodiscard]] double error_m() const;
  [[nodiscard]] double error_rad() const;
  [[nodiscard]] double speed_mps() const { return v_.norm(); }
  [[nodiscard]] double angular_speed_rps() const { return w_.norm(); }

 private:
  [[nodiscard]] Eigen::Vector3d theta_u() const;  // goal rotation * reference rotation^T

  PoseServoGains gains_;
  Eigen::Isometry3d ref_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero(), w_ = Eigen::Vector3d::Zero();
};

}  // namespace bimanip::control
