#include "bimanip/robot/straight_line_ik.hpp"

namespace bimanip::robot {

std::optional<std::vector<JointVector>> straight_line_ik(const ArmKinematics& kin,
                                                         const Eigen::Isometry3d& T_world_base,
                                                         const Eigen::Isometry3d& T_world_from,
                                                         const Eigen::Isometry3d& T_world_to,
                                                         const JointVector& q_from, int steps,
                                                         bool include_end, double max_step_rad) {
  const Eigen::Quaterniond r0(T_world_from.linear()), r1(T_world_to.linear());
  const Eigen::Isometry3d T_base_world = T_world_base.inverse();
  std::vector<JointVector> points;
  JointVector q = q_from;
  for (int k = 1; k < steps + (include_end ? 1 : 0); ++k) {
    const double t = static_cast<double>(k) / steps;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = r0.slerp(t, r1).toRotationMatrix();
    T.translation() = (1 - t) * T_world_from.translation() + t * T_world_to.translation();
    const auto next = kin.inverse_nearest(T_base_world * T, q);
    if (!next || (*next - q).cwiseAbs().maxCoeff() > max_step_rad) return std::nullopt;
    q = *next;
    points.push_back(q);
  }
  return points;
}

std::optional<JointVector> straight_line_in_reach(const ArmKinematics& kin,
                                                  const Eigen::Isometry3d& T_world_base,
                                                  const JointVector& q_from,
                                                  const Eigen::Isometry3d& T_world_to,
                                                  double margin_rad) {
  const auto line = straight_line_ik(kin, T_world_base, T_world_base * kin.T_base_tool(q_from),
                                     T_world_to, q_from, 10, true, 0.35);
  if (!line) return std::nullopt;
  for (const JointVector& p : *line)
    for (int j = 0; j < p.size(); ++j) {
      const JointModel& jm = kin.model().joints[static_cast<std::size_t>(j)];
      if (p[j] < jm.lower_rad + margin_rad || p[j] > jm.upper_rad - margin_rad) return std::nullopt;
    }
  return line->back();
}

}  // namespace bimanip::robot
