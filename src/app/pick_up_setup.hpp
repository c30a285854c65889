#pragma once
// The run's pick-up from the table (agents::PickUpTask) on the cell's cameras and kinematics:
// the global camera's table finder, the eye-in-hand camera's sticker-grid pose, the close view
// from the nearer arm, and task::plan_pick_up.

#include "bimanip/agents/pick_up_task.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/obstacle_box.hpp"

namespace bimanip::app {

// `execution`: the run's (its transit checker included); `pre_grasp_offset_m`: the planner's.
agents::PickUpTaskConfig pick_up_config(const robot::CellModel& model,
                                        const sim::ObstacleBox& table,
                                        const agents::PlanExecutionOptions& execution,
                                        double pre_grasp_offset_m);

}  // namespace bimanip::app
