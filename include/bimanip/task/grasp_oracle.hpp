#pragma once
// What the planner needs to know about the two arms: for a tool pose in the world, the joint
// solutions within limits (or why there are none), the nearest solution to a seed (to follow a
// wrist turn continuously), and forward kinematics (to re-check a plan independently).
// CellGraspOracle implements it with robot/'s ArmKinematics; tests may use simpler arms.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/effector/per_arm.hpp"
#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::task {

using effector::Arm;
using effector::kArms;
using effector::other;
using effector::PerArm;
using robot::JointVector;

class GraspOracle {
 public:
  virtual ~GraspOracle() = default;
  // All solutions of `arm` reaching T_world_tool within the joint limits; when there
  // is none, `why` (if given) says which limit or reach fails.
  [[nodiscard]] virtual std::vector<JointVector> solutions(Arm arm,
                                                           const Eigen::Isometry3d& T_world_tool,
                                                           std::string* why) const = 0;
  [[nodiscard]] virtual std::optional<JointVector> nearest(Arm arm,
                                                           const Eigen::Isometry3d& T_world_tool,
                                                           const JointVector& seed) const = 0;
  [[nodiscard]] virtual Eigen::Isometry3d forward(Arm arm, const JointVector& q) const = 0;
  [[nodiscard]] virtual bool within_limits(Arm arm, const JointVector& q) const = 0;
  // Whether the two arms at q0 (arm1) and q1 (arm2) keep clear of each other while both
  // hold the cube; `why` names the colliding parts. Arms without a body model are always clear.
  [[nodiscard]] virtual bool arms_clear(const JointVector& q0, const JointVector& q1,
                                        std::string* why) const {
    (void)q0, (void)q1, (void)why;
    return true;
  }
};

}  // namespace bimanip::task
