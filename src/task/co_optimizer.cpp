#include "bimanip/task/co_optimizer.hpp"

#include "bimanip/task/manipulation_planner.hpp"

namespace bimanip::task {

CoOptimized choose_fastest(const PlanningCell& cell,
                           const std::vector<std::vector<cube::FaceTurn>>& candidates,
                           const PlanTime& time) {
  CoOptimized out;
  out.candidates = static_cast<int>(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    ManipulationPlan plan = plan_optimal(cell, candidates[i]);
    const double t_s = !plan.feasible ? plan.estimated_time_s
                       : time         ? time(plan)
                                      : plan.estimated_time_s;
    if (i == 0) {
      out.first_time_s = t_s;
      out.best = plan;  // kept even if infeasible, for its reason
    }
    if (!plan.feasible) continue;
    if (out.best_index < 0 || t_s < out.best_time_s) {
      out.best = std::move(plan);
      out.best_index = static_cast<int>(i);
      out.best_time_s = t_s;
    }
  }
  return out;
}

}  // namespace bimanip::task
