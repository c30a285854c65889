#include "bimanip/task/manipulation_plan.hpp"

namespace bimanip::task {
namespace {
int closures_of(const Transition& t) {
  int n = 0;
  for (int i = 0; i < t.count; ++i) n += closures(t.ops[static_cast<std::size_t>(i)]);
  return n;
}
}  // namespace

int ManipulationPlan::gripper_closures() const {
  int n = closures_of(initial);
  for (const auto& t : between) n += closures_of(t);
  return n;
}

RegraspCounts ManipulationPlan::regrasps(const PlanningCell& cell) const {
  RegraspCounts r;
  for (const auto& t : between) {
    for (int i = 0; i < t.count; ++i) {
      switch (t.ops[static_cast<std::size_t>(i)].kind) {
        case OpKind::FullRegrasp:
          ++r.full;
          break;
        case OpKind::Slide:
          ++r.slide;
          break;
        case OpKind::Transfer:
          ++r.transfer;
          break;
        default:
          break;
      }
    }
  }
  for (std::size_t k = 1; k < turns.size(); ++k)
    if (f1_arm(cell, turns[k].before) != f1_arm(cell, turns[k - 1].before)) ++r.handover;
  return r;
}

void total_time(ManipulationPlan& plan) {
  double t = plan.initial.cost_s + plan.release.cost_s;
  for (const auto& turn : plan.turns) t += turn.option.cost_s;
  for (const auto& tr : plan.between) t += tr.cost_s;
  plan.estimated_time_s = t;
}

}  // namespace bimanip::task
