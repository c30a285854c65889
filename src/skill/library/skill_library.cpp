#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

const std::vector<SkillDefinition>& skill_library() {
  static const std::vector<SkillDefinition> all{localize_skill(), reach_skill(), grasp_skill(),
                                                turn_skill(), release_skill(), move_skill(),
                                                lift_skill()};
  return all;
}

const SkillDefinition& find_skill(const std::string& name) {
  std::vector<std::string> known;
  for (const SkillDefinition& d : skill_library()) {
    if (d.name == name) return d;
    known.push_back(d.name);
  }
  throw std::invalid_argument(
      fmt::format("no skill named '{}' (known: {})", name, fmt::join(known, ", ")));
}

void check_jaw_width(const robot::GripperModel& gripper, const std::string& skill,
                     const std::string& parameter, double width_m) {
  if (width_m < gripper.min_width_m || width_m > gripper.max_width_m) {
    throw skill::ParameterError(
        fmt::format("{}: parameter '{}' = {:g} m is outside the jaw range [{:g}, {:g}] m", skill,
                    parameter, width_m, gripper.min_width_m, gripper.max_width_m));
  }
}

Eigen::Isometry3d grasp_pose(const robot::CellModel& cell, Arm arm,
                             const Eigen::Isometry3d& T_world_cube, double depth_m) {
  Eigen::Vector3d approach =
      T_world_cube.translation() - cell.T_world_base[index(arm)].translation();
  approach.z() = 0.0;
  if (approach.norm() < 1e-9)
    throw std::invalid_argument("grasp_pose: the cube is right above the arm's base");
  approach.normalize();
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitZ().cross(approach);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = closing.cross(approach);
  T.linear().col(1) = closing;
  T.linear().col(2) = approach;
  T.translation() = T_world_cube.translation() - approach * (0.5 * cell.cube_size_m - depth_m);
  return T;
}

}  // namespace bimanip::skill::library
