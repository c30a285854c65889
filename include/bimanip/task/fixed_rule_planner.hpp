#pragma once
// The baseline: the original system's fixed rule. Before every face turn both grippers let go
// and grasp again in turn (a full hand-over: no slides, no keeping a grasp), the cube keeps its
// orientation unless the face cannot be turned where it is, the grasps are the first feasible
// ones in a fixed order (no costs compared, no look-ahead), and the f1 arm always turns (the
// positive way for half turns, when its wrist range allows). Feasible like every plan: each
// grasp comes from the same cell model and is checked the same way.

#include <vector>

#include "bimanip/task/manipulation_plan.hpp"

namespace bimanip::task {

ManipulationPlan plan_fixed(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves);

}  // namespace bimanip::task
