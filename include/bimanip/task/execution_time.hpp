#pragma once
// The robot time of a skill plan as the cell executes it, the estimate `bimanip run` reports: one
// step at a time (the MP runs each step as its own phase; a route during a carry, below), every
// motion through its via-points timed by the arm's own trajectory generator
// (control::JointPathTrajectory at the joint limits, from where the arm's previous step left it),
// and each skill's gripper, sensing and guarded moves at their measured durations (ExecutionTimes,
// from `bimanip bench run`'s time by skill). The planner's search costs transitions by its
// MotionTimeModel; this re-times the plan it chose.

#include <yaml-cpp/yaml.h>

#include <map>
#include <vector>

#include "bimanip/effector/per_arm.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::task {

// Each skill's time besides its joint motion through the step's via-points (seconds).
struct ExecutionTimes {
  double reach_s = 0.86;    // open the jaws, transit, look with the eye camera, approach
  double grasp_s = 1.01;    // insert, close, squeeze to the grip force
  double release_s = 0.64;  // open compliant, retreat along the approach
  double turn_s = 1.78;     // per quarter turn: rotate torque-limited, ease, settle, grip
  // A turn the cube is lifted off its support for (lifts_off_support): the lift and the set-down
  // (0.80 + 0.86 s over seeds 1..20); 0 where the run turns on the post (post_lift_m 0).
  double post_lift_s = 1.66;
  double transfer_s = 0.0;         // a carry is its path
  double joint_speed_scale = 1.0;  // of the joints' limits (control::ArmControllerConfig's)
  // A Reach by the other arm right after a carry runs its route during the carry
  // (agents::PlanExecutionOptions::reach_during_carry): only what outlasts the carry counts. The
  // MP keeps a route for after the carry where the two paths would come near each other (6 of 33
  // on seed 1), which this does not know.
  bool routes_during_carry = true;
};
// The `planner.execution_times` section; std::invalid_argument naming a bad or unknown key.
ExecutionTimes load_execution_times(const YAML::Node& section);

struct ExecutionEstimate {
  double total_s = 0.0;
  std::map<SkillKind, double> by_skill_s;  // each kind's time, its motions included
};

// `start` is each arm's joints when the plan begins.
ExecutionEstimate estimate_execution(const std::array<robot::ArmModel, 2>& arms,
                                     const std::vector<SkillStep>& steps,
                                     const effector::PerArm<JointVector>& start,
                                     const ExecutionTimes& times = {});

}  // namespace bimanip::task
