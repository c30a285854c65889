#pragma once
// The planner's oracle on the real cell: robot/'s closed-form inverse kinematics of each arm
// placed in the world, its forward kinematics and limits, and its capsule model of links,
// gripper bodies and jaws for the clearance between the arms.

#include "bimanip/robot/cell_kinematics.hpp"
#include "bimanip/task/grasp_oracle.hpp"

namespace bimanip::task {

class CellGraspOracle : public GraspOracle {
 public:
  // Keeps a reference to `cell`. Arms closer than `min_clearance_m` count as colliding.
  explicit CellGraspOracle(const robot::CellKinematics& cell, double min_clearance_m = 0.005);

  [[nodiscard]] std::vector<JointVector> solutions(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                                   std::string* why) const override;
  [[nodiscard]] std::optional<JointVector> nearest(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                                   const JointVector& seed) const override;
  [[nodiscard]] Eigen::Isometry3d forward(Arm arm, const JointVector& q) const override;
  [[nodiscard]] bool within_limits(Arm arm, const JointVector& q) const override;
  [[nodiscard]] bool arms_clear(const JointVector& q0, const JointVector& q1,
                                std::string* why) const override;

 private:
  const robot::CellKinematics& cell_;
  double min_clearance_m_;
  double jaw_opening_m_;
};

}  // namespace bimanip::task
