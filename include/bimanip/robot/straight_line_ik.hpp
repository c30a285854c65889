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

}  // namespace bimanip::robot
