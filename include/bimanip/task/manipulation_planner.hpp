#pragma once
// The optimal planner: a shortest path, by dynamic programming over the turn sequence, through
// the configurations ready for each turn and those each turn leaves, with the transition and
// turn costs of the motion-time model. Exact under the model: no option is pruned except the
// infeasible ones.

#include <string>
#include <vector>

#include "bimanip/task/manipulation_plan.hpp"
#include "bimanip/task/turn_graph.hpp"

namespace bimanip::task {

// On the cell's precomputed graph (cell.graph()).
ManipulationPlan plan_optimal(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves);
ManipulationPlan plan_optimal(const TurnGraph& graph, const std::vector<cube::FaceTurn>& moves);

// The cheapest of the transitions the model allows from `from` to `to` (nothing if none).
std::optional<Transition> best_transition(const PlanningCell& cell, const CellConfig& from,
                                          const CellConfig& to, std::vector<Transition>& scratch);

// A plan for `moves` with nothing planned yet; `complete` when that is already the answer: no
// moves (feasible, empty) or a face no configuration can turn (infeasible, with the reason).
ManipulationPlan plan_shell(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves,
                            std::string strategy, bool& complete);

}  // namespace bimanip::task
