#include "bimanip/task/cell_grasp_oracle.hpp"

#include <cmath>

#include "bimanip/robot/capsule.hpp"

namespace bimanip::task {

CellGraspOracle::CellGraspOracle(const robot::CellKinematics& cell, double min_clearance_m)
    : cell_(cell),
      min_clearance_m_(min_clearance_m),
      jaw_opening_m_(cell.model().cube_size_m * std::sqrt(2.0)) {}  // jaws across a face diagonal

std::vector<JointVector> CellGraspOracle::solutions(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                                    std::string* why) const {
  robot::IkFailure failure{robot::IkFailure::Reason::OutOfReach, ""};
  const int i = index(arm);
  auto out = cell_.arm(i).inverse_all(cell_.T_base_tool_for(i, T_world_tool), &failure);
  if (out.empty() && why != nullptr) *why = failure.message;
  return out;
}

std::optional<JointVector> CellGraspOracle::nearest(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                                    const JointVector& seed) const {
  return cell_.arm(index(arm))
      .inverse_nearest(cell_.T_base_tool_for(index(arm), T_world_tool), seed);
}

Eigen::Isometry3d CellGraspOracle::forward(Arm arm, const JointVector& q) const {
  return cell_.T_world_tool(index(arm), q);
}

bool CellGraspOracle::within_limits(Arm arm, const JointVector& q) const {
  return cell_.arm(index(arm)).within_limits(q);
}

bool CellGraspOracle::arms_clear(const JointVector& q0, const JointVector& q1,
                                 std::string* why) const {
  const robot::ArmCapsules a = cell_.capsules(0, q0, jaw_opening_m_);
  const robot::ArmCapsules b = cell_.capsules(1, q1, jaw_opening_m_);
  for (int i = 0; i < a.count; ++i)
    for (int j = 0; j < b.count; ++j) {
      const double c = robot::clearance(a.capsules[static_cast<std::size_t>(i)],
                                        b.capsules[static_cast<std::size_t>(j)]);
      if (c < min_clearance_m_) {
        if (why != nullptr)
          *why = std::string("arm1 ") + a.names[static_cast<std::size_t>(i)] + " vs arm2 " +
                 b.names[static_cast<std::size_t>(j)] + " clearance " + std::to_string(c) + " m";
        return false;
      }
    }
  return true;
}

}  // namespace bimanip::task
