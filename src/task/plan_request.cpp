#include "bimanip/task/plan_request.hpp"

#include <chrono>
#include <stdexcept>

#include "bimanip/common/clock.hpp"
#include "bimanip/task/co_optimizer.hpp"
#include "bimanip/task/fixed_rule_planner.hpp"

namespace bimanip::task {
namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

PlanResult make_plan(const PlannerSetup& setup, cube::TwoPhaseSolver& solver,
                     const PlanRequest& request) {
  if (request.strategy != "optimal" && request.strategy != "fixed")
    throw std::invalid_argument("unknown strategy '" + request.strategy + "' (optimal or fixed)");
  if (request.alternatives < 1) throw std::invalid_argument("--alternatives must be at least 1");
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = common::thread_cpu_ms();
  PlanResult out;
  std::vector<std::vector<cube::FaceTurn>> candidates;
  if (request.cube) {
    // The fixed rule takes the solver's shortest; the optimal planner compares alternatives.
    const int count = request.strategy == "fixed" ? 1 : request.alternatives;
    try {
      for (auto& s : solver.alternatives(*request.cube, count, request.max_extra_moves,
                                         request.solver_time_ms, 21, request.solver_max_nodes))
        candidates.push_back(std::move(s.turns));
    } catch (const cube::SolveError&) {
      // A loaded machine can miss the short budget: one plain solve with a generous one.
      cube::SolveOptions options;
      options.time_limit_ms = 20 * request.solver_time_ms;
      options.max_nodes = 20 * request.solver_max_nodes;
      candidates.push_back(solver.solve(*request.cube, options).turns);
    }
    if (candidates.empty()) throw std::runtime_error("the solver found no solution in its budget");
  } else {
    candidates.push_back(request.moves);
  }
  out.solver_ms = ms_since(t0);
  out.shortest = candidates.front();
  if (request.strategy == "fixed") {
    out.plan = plan_fixed(setup.cell(), candidates.front());
    out.shortest_time_s = out.chosen_time_s = out.plan.estimated_time_s;
  } else {
    CoOptimized best = choose_fastest(setup.cell(), candidates, request.executed_time);
    out.plan = std::move(best.best);
    out.candidates = best.candidates;
    out.chosen = std::max(0, best.best_index);
    out.shortest_time_s = best.first_time_s;
    out.chosen_time_s = best.best_time_s;
  }
  out.steps = to_skills(setup.cell(), out.plan);
  out.planning_ms = ms_since(t0);
  out.planning_cpu_ms = common::thread_cpu_ms() - cpu0;
  return out;
}

}  // namespace bimanip::task
