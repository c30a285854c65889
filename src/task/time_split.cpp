#include "bimanip/task/time_split.hpp"

#include <algorithm>

namespace bimanip::task {
namespace {

// The part of an operation's cost that does not depend on any joint motion.
double fixed_part(const MotionTimes& t, const Operation& op) {
  switch (op.kind) {
    case OpKind::Grasp:
      return t.approach_s + t.gripper_close_s;
    case OpKind::Slide:
      return t.gripper_open_s + t.slide_s + t.gripper_close_s;
    case OpKind::FullRegrasp:
      return t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
    case OpKind::Transfer:  // a carry during the first grasps has no gripper action of its own
      return op.other_from == kHome ? 0.0
                                    : t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
    case OpKind::Release:
      return t.gripper_open_s + t.retract_s;
  }
  return 0.0;
}

void add(const MotionTimes& t, const Transition& tr, TimeSplit& split) {
  for (int i = 0; i < tr.count; ++i) {
    const Operation& op = tr.ops[static_cast<std::size_t>(i)];
    // An operation overlapping the previous one adds at most its cost.
    const double fixed = std::min(fixed_part(t, op), op.cost_s);
    split.gripper_s += fixed;
    split.arm_motion_s += op.cost_s - fixed;
  }
}

}  // namespace

TimeSplit time_split(const PlanningCell& cell, const ManipulationPlan& plan) {
  const MotionTimes& t = cell.motion().times();
  TimeSplit split;
  add(t, plan.initial, split);
  for (const auto& tr : plan.between) add(t, tr, split);
  add(t, plan.release, split);
  for (const auto& turn : plan.turns) {
    split.turn_overhead_s += t.turn_overhead_s;
    split.turn_motion_s += turn.option.cost_s - t.turn_overhead_s;
  }
  return split;
}

}  // namespace bimanip::task
