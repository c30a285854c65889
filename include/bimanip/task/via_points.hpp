#pragma once
// The joint via-points of a plan's motions, from the cell model's kinematics alone (no simulator):
// the routes that keep open jaws out of the cube and the way a held cube is carried. Each
// SkillStep's `via` is filled in; the skills that run the steps go through them in order:
// - Reach: from the arm's previous grasp round to the new one (waypoints at reach_far_m from a
//   centre moving between the two grasp points, about every 30 degrees of tool rotation, each at
//   the roll about the approach nearest the straight joint line between the two grasps), then
//   the pre-grasp pose (pre_grasp_offset_m back along the approach) or the look pose beside it
//   last; without such a route (from a far pose, or a swing under 30 degrees), the far point
//   reach_far_m back along the approach first. A single joint motion between two grasps of
//   different sides swings the open jaws through the cube.
// - Release: after the retreat to the pre-grasp pose, the far point (out of the way of a carry
//   by the other arm); none for a slide, which comes straight back.
// - Transfer: by waypoints on the straight line between the two tool poses (every 3 cm or 20
//   degrees) to the placement (q_target last); up first (carry_lift_m) where the cube stood on a
//   support, and straight down last onto one: a cube slid across its support would be dragged
//   out of the jaws. Between mid-air placements, neither.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::task {

struct ViaPointOptions {
  // From far poses (home, the viewing pose) a joint motion straight to the pre-grasp swings the
  // open jaws through the cube: Reach goes this far back along the approach first (> 0).
  double reach_far_m = 0.15;
  double pre_grasp_offset_m = 0.06;  // the planner's pre_grasp_offset (task.yaml)
  double carry_lift_m = 0.03;        // a Transfer leaves and arrives this much higher
  // Reach's route ends where the hand's eye camera looks from: the pre-grasp pose shifted so the
  // camera is on the approach axis (robot::eye_on_approach_axis; the pre-grasp pose where that
  // is out of reach). A Reach that looks goes there anyway before it aligns: without it the
  // route stopped at the pre-grasp pose and the transit went 7 cm sideways from it.
  bool route_to_look_pose = false;
};

// A pose a step needs is out of the arm's reach: which step, which pose, and the IK's reason.
class ViaPointError : public std::runtime_error {
 public:
  ViaPointError(std::size_t step, std::string check, const std::string& what)
      : std::runtime_error(what), step_(step), check_(std::move(check)) {}
  [[nodiscard]] std::size_t step() const { return step_; }
  [[nodiscard]] const std::string& check() const { return check_; }  // "pre_grasp_reachable", ...

 private:
  std::size_t step_;
  std::string check_;
};

// The joints along a carry's straight tool motion from `from` to `to` (`to` too with
// `include_end`), a point every 3 cm or 20 degrees, each IK solution nearest the last from
// `q_from` (no joint moving over 0.5 rad between points); nullopt where a point is out of reach.
std::optional<std::vector<JointVector>> carry_line(const robot::ArmKinematics& kin,
                                                   const Eigen::Isometry3d& T_world_base,
                                                   const Eigen::Isometry3d& from,
                                                   const Eigen::Isometry3d& to,
                                                   const JointVector& q_from, bool include_end);

// Fills every step's `via`. Throws ViaPointError where a pose the step cannot do without is out
// of reach (a pre-grasp pose, a carry's lifted pose); optional waypoints out of reach are left
// out (the motion then goes straight).
void add_via_points(const robot::CellModel& cell, std::vector<SkillStep>& steps,
                    const ViaPointOptions& options = {});

}  // namespace bimanip::task
