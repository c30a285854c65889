#pragma once
// Picking the cube up where it lies on the table and bringing it to the handling pose, where the
// plans begin: one arm reaches it from above (an f2 grasp on the face that is up), grasps it,
// carries it to the post (up, to beside the post, over it: the held face now towards the arm),
// puts it down on it in the orientation nearest in joints and goes back to where it started. The
// skills are the plans' own (task::SkillStep: Reach, Grasp, Transfer, Release), with their
// via-points.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/task/skill_plan.hpp"
#include "bimanip/task/via_points.hpp"

namespace bimanip::task {

struct PickUpOptions {
  // The carry lifts the cube this far off the table, goes to this far beside the post's axis
  // (towards the arm) at this height over its placement, then over it and down: a cube turned
  // anyhow reaches 49 mm below its centre, the 16 mm post 8 mm from its axis.
  double carry_lift_m = 0.06;
  double beside_post_m = 0.1;
  ViaPointOptions via;  // the plans' (its Reach routes and the Release's way out)
};

// No arm can pick the cube up: each arm's reason, with its column's distance ("arm1: the cube
// 1.079 m from its column: f2@U/r3 from above: ..."; the IK's, or a via-point's).
class PickUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PickUpPlan {
  Arm arm = Arm::A1;
  GraspId grasp;
  int orientation = 0;  // of the 24, on the post (cube_orientation.hpp)
  Eigen::Isometry3d T_world_cube_placed = Eigen::Isometry3d::Identity();
  std::vector<SkillStep> steps;  // Reach, Grasp, Transfer, Release, via-points filled in
};

// The cube at T_world_cube (resting on a face), both arms at q_now: the arm whose column is
// nearer tries first. Throws PickUpError naming each arm's reason when neither can.
PickUpPlan plan_pick_up(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                        const std::array<JointVector, 2>& q_now, const PickUpOptions& options = {});

}  // namespace bimanip::task
