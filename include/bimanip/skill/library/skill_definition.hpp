#pragma once
// A manipulation skill of the library: its name, its typed parameters, and how to build its
// automaton for one arm of a cell. build() validates the parameters first (errors name them).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bimanip/skill/automaton.hpp"
#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/skill/parameters.hpp"

namespace bimanip::skill::library {

using skill::Automaton;
using skill::ParameterSchema;
using skill::ParameterSet;

struct SkillDefinition {
  std::string name;
  std::string description;
  std::function<ParameterSchema()> schema;
  std::function<std::shared_ptr<Automaton>(CellIo&, Arm, const ParameterSet&)> build;
  // Parameters that make sense in the given cell (for listings, exports and examples).
  std::function<ParameterSet(const robot::CellModel&, Arm)> example;
};

SkillDefinition localize_skill();
SkillDefinition reach_skill();
SkillDefinition grasp_skill();
SkillDefinition turn_skill();
SkillDefinition release_skill();
SkillDefinition move_skill();
SkillDefinition lift_skill();

// Localize, Reach, Grasp, Turn, Release, Move, Lift.
const std::vector<SkillDefinition>& skill_library();
// Throws std::invalid_argument listing the known skills if `name` is not one.
const SkillDefinition& find_skill(const std::string& name);

// Throws ParameterError naming `skill` and `parameter` if `width_m` is outside the jaw range.
void check_jaw_width(const robot::GripperModel& gripper, const std::string& skill,
                     const std::string& parameter, double width_m);

// Tool pose of `arm` grasping the cube at `T_world_cube`: jaw centre `depth_m` inside the cube's
// face towards the arm, approaching along the line between the bases, jaws closing along world y
// (arm1) or -y (arm2, facing it). Used by examples and tests.
Eigen::Isometry3d grasp_pose(const robot::CellModel& cell, Arm arm,
                             const Eigen::Isometry3d& T_world_cube, double depth_m);

}  // namespace bimanip::skill::library
