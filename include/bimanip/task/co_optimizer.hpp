#pragma once
// Solver co-optimization: of several solutions of near-minimal length, plan each and keep the
// one the robot executes fastest, not the one with the fewest moves.

#include <functional>
#include <vector>

#include "bimanip/task/manipulation_plan.hpp"

namespace bimanip::task {

// A feasible plan's robot time as the choice counts it.
using PlanTime = std::function<double(const ManipulationPlan&)>;

struct CoOptimized {
  ManipulationPlan best;
  int best_index = -1;  // which candidate won
  int candidates = 0;
  double first_time_s = 0.0;  // the plan of candidates[0] (the solver's shortest)
  double best_time_s = 0.0;   // the winner's
  [[nodiscard]] double saving_s() const { return first_time_s - best_time_s; }
};

// Plans every candidate optimally; infeasible ones are skipped. `best.feasible` is false only
// if none is feasible (then `best.reason` is the first candidate's). The times compared are the
// plans' own estimates (the search's model), or `time`'s when given (the cell's execution).
CoOptimized choose_fastest(const PlanningCell& cell,
                           const std::vector<std::vector<cube::FaceTurn>>& candidates,
                           const PlanTime& time = {});

}  // namespace bimanip::task
