#pragma once
// Shared by the control tests: arm1 of config/cell.yaml and a joint configuration in front of it.
#include <gtest/gtest.h>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::control::testing {

inline const robot::ArmKinematics& arm1() {
  static const robot::ArmKinematics kin(robot::load_cell_model(robot::default_cell_path()).arms[0]);
  return kin;
}

// Tool at (0.85, 0, 1.2) in the base, approach (tool z) along base x, closing (tool y) along base
// y.
inline Eigen::Isometry3d T_base_tool_front() {
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d::UnitX();
  R.col(1) = Eigen::Vector3d::UnitY();
  R.col(0) = R.col(1).cross(R.col(2));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.85, 0.0, 1.2);
  return T;
}

inline effector::JointVector q_front() {
  const auto q = arm1().inverse_nearest(T_base_tool_front(), effector::JointVector::Zero());
  EXPECT_TRUE(q.has_value());
  return q.value_or(effector::JointVector::Zero());
}

}  // namespace bimanip::control::testing
