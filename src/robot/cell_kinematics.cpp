#include "bimanip/robot/cell_kinematics.hpp"

namespace bimanip::robot {

CellKinematics::CellKinematics(CellModel cell)
    : cell_(std::move(cell)), arms_{ArmKinematics(cell_.arms[0]), ArmKinematics(cell_.arms[1])} {
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t j = 0; j < 6; ++j) link_names_[a][j] = cell_.arms[a].joints[j].name + " link";
}

ArmFrames CellKinematics::frames(int i, const JointVector& q) const {
  const ArmModel& m = arm(i).model();
  ArmFrames f;
  f.T_world_base = T_world_base(i);
  f.T_world_flange = f.T_world_base * arm(i).T_base_flange(q);
  f.T_world_sensor = f.T_world_flange * m.T_flange_sensor;
  f.T_world_tool = f.T_world_flange * m.T_flange_tool;
  f.T_world_camera = f.T_world_flange * m.T_flange_camera;
  return f;
}

Eigen::Isometry3d CellKinematics::T_world_tool(int i, const JointVector& q) const {
  return T_world_base(i) * arm(i).T_base_tool(q);
}

Eigen::Isometry3d CellKinematics::T_base_tool_for(int i,
                                                  const Eigen::Isometry3d& T_world_tool) const {
  return T_world_base(i).inverse() * T_world_tool;
}

ArmCapsules CellKinematics::capsules(int i, const JointVector& q, double jaw_opening_m) const {
  const ArmModel& m = arm(i).model();
  const auto joints = arm(i).T_base_joints(q);
  const Eigen::Isometry3d& T_wb = T_world_base(i);
  ArmCapsules out;
  const auto radius = [&](std::size_t j) {
    return j < m.link_radius_m.size() ? m.link_radius_m[j] : 0.05;
  };
  for (std::size_t j = 0; j + 1 < 6; ++j) {
    const Eigen::Vector3d a = T_wb * joints[j].translation();
    const Eigen::Vector3d b = T_wb * joints[j + 1].translation();
    if ((b - a).norm() < 1e-6) continue;  // joints sharing an origin (the wrist centre)
    out.names[std::size_t(out.count)] = link_names_[std::size_t(i)][j].c_str();
    out.capsules[std::size_t(out.count++)] = {a, b, radius(j)};
  }
  // Gripper body: from the flange to where the jaws start, its cap ending there.
  const Eigen::Isometry3d T_wt = T_wb * joints[5] * m.T_flange_tool;
  const double half_depth = 0.5 * m.gripper.jaw_depth_m;
  const double body_r = radius(5);
  const Eigen::Vector3d flange = T_wb * joints[5].translation();
  const Eigen::Vector3d jaw_base = T_wt * Eigen::Vector3d(0, 0, -half_depth);
  const Eigen::Vector3d body_end =
      jaw_base - (jaw_base - flange).normalized() * std::min(body_r, (jaw_base - flange).norm());
  out.names[std::size_t(out.count)] = "gripper";
  out.capsules[std::size_t(out.count++)] = {flange, body_end, body_r};
  // Jaws: fingers just outside the gripped width, along the approach axis.
  out.first_jaw = out.count;
  const double y = 0.5 * jaw_opening_m + kJawRadius;
  const double z = std::max(0.0, half_depth - kJawRadius);
  for (int side : {-1, 1}) {
    out.names[std::size_t(out.count)] = side < 0 ? "jaw0" : "jaw1";
    out.capsules[std::size_t(out.count++)] = {T_wt * Eigen::Vector3d(0, side * y, -z),
                                              T_wt * Eigen::Vector3d(0, side * y, z), kJawRadius};
  }
  return out;
}

}  // namespace bimanip::robot
