#pragma once
// Where a plan's robot time goes: the fixed gripper and guarded-move times (open, close,
// approach, retract, slide shift), the arms' free joint motions (reaches, moves between grasps,
// carries of the cube), the face turns' wrist motions and their compliant start/stop overhead.
// The four parts add up to the plan's estimated_time_s; `bench plan` reports them per strategy.

#include "bimanip/task/manipulation_plan.hpp"

namespace bimanip::task {

struct TimeSplit {
  double gripper_s = 0.0;        // open, close, approach, retract, slide shift
  double arm_motion_s = 0.0;     // joint motions between grasps and carries (what overlaps left)
  double turn_motion_s = 0.0;    // the turning wrists
  double turn_overhead_s = 0.0;  // compliant start and stop of each turn
  [[nodiscard]] double total_s() const {
    return gripper_s + arm_motion_s + turn_motion_s + turn_overhead_s;
  }
};

TimeSplit time_split(const PlanningCell& cell, const ManipulationPlan& plan);

}  // namespace bimanip::task
