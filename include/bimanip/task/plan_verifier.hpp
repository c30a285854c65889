#pragma once
// Re-checks a skill plan without the planner: replays the skills on a model of the cell that
// only knows forward kinematics, joint limits, the arms' clearance and the cube, and checks every
// grasp's tool pose (FK of its joint goal against the grasp it claims on the cube where the cube
// is at that moment), that the arms keep clear whenever both hold the cube, that the cube is
// always held, that turns are made with one f1 and one f2 grasp on the turned face's axis and
// sweep the wrist through the claimed angle within the limits, and applies the turns to the cube.

#include <string>
#include <vector>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/task/planning_cell.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::task {

struct Verification {
  bool ok = true;
  std::string error;  // the first failed check, naming the step
  int grasps_checked = 0;
  std::vector<cube::FaceTurn> turns_made;  // as the replay saw them, in the cube frame
  cube::CubieCube final_cube;
};

// `start_T_world_cube`: the cube's pose before the first grasp.
Verification verify_plan(const GraspOracle& oracle, const robot::GraspGeometry& geometry,
                         const Eigen::Isometry3d& start_T_world_cube, const cube::CubieCube& start,
                         const std::vector<SkillStep>& steps);

}  // namespace bimanip::task
