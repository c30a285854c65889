#pragma once
// Straight-line Cartesian motion of a frame: translation along the segment, rotation along the
// geodesic (slerp), both driven by one trapezoidal profile on the path parameter so that the
// linear and angular velocity and acceleration limits all hold.

#include <Eigen/Geometry>

#include "bimanip/control/trapezoidal_profile.hpp"

namespace bimanip::control {

struct CartesianLimits {
  double max_linear_velocity = 0.2;       // m/s
  double max_linear_acceleration = 0.5;   // m/s^2
  double max_angular_velocity = 0.8;      // rad/s
  double max_angular_acceleration = 2.0;  // rad/s^2
};

struct CartesianSample {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();  // in the frame the poses are in
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

class CartesianTrajectory {
 public:
  CartesianTrajectory() = default;
  CartesianTrajectory(const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                      const CartesianLimits& limits);

  [[nodiscard]] double duration() const { return profile_.duration(); }
  [[nodiscard]] CartesianSample sample(double t) const;
  [[nodiscard]] const Eigen::Isometry3d& goal() const { return goal_; }

 private:
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d delta_ = Eigen::Vector3d::Zero();
  Eigen::AngleAxisd rotation_{0.0, Eigen::Vector3d::UnitZ()};  // start -> goal, in the outer frame
  TrapezoidalProfile profile_;                                 // on the path parameter s in [0, 1]
};

}  // namespace bimanip::control
