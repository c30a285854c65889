#pragma once
// Joint configurations along a straight tool motion: the tool's position on the segment and its
// rotation on the shortest arc (slerp), each point solved by IK nearest the one before, so that
// the arm follows one branch (a carry's waypoints, whether a look pose is in reach).

#include <optional>
#include <vector>

#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::robot {

// The points at fractions k / steps of the way, k = 1 .. steps - 1, and k = steps too when
// `include_end`; nullopt when a point has no IK solution or some joint would move more than
// `max_step_rad` from the previous point (`q_from` before the first).
std::optional<std::vector<JointVector>> straight_line_ik(const ArmKinematics& kin,
                                                         const Eigen::Isometry3d& T_world_base,
                                                         const Eigen::Isometry3d& T_world_from,
                                                         const Eigen::Isometry3d& T_world_to,
                                                         const JointVector& q_from, int steps,
                                                         bool include_end, double max_step_rad);

// Whether the tool goes straight from where joints `q_from` put it to `T_world_to` on one branch
// (ten steps, no joint moving over 0.35 rad between them) with every joint at least `margin_rad`
// inside its limits all the way: a joint at its limit stops the arm with a jolt the wrist reads as
// a contact (16 N, arm2's joint 3 at a look pose on seed 11). Returns the joints at the end.
std::optional<JointVector> straight_line_in_reach(const ArmKinematics& kin,
                                                  const Eigen::Isometry3d& T_world_base,
                                                  const JointVector& q_from,
                                                  const Eigen::Isometry3d& T_world_to,
                                                  double margin_rad = 0.05);

}  // namespace bimanip::robot
