#include "bimanip/task/plan_benchmark.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "bimanip/cube/random_cube.hpp"
#include "bimanip/task/fixed_rule_planner.hpp"
#include "bimanip/task/plan_request.hpp"
#include "bimanip/task/plan_verifier.hpp"

namespace bimanip::task {
namespace {

nlohmann::json distribution(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return {{"mean", mean},      {"min", v.front()}, {"p10", at(0.1)},
          {"median", at(0.5)}, {"p90", at(0.9)},   {"max", v.back()}};
}

// Feasible and correct by an independent replay: every grasp by FK, the cube ends solved.
bool verified(const PlannerSetup& setup, const cube::CubieCube& start, const ManipulationPlan& plan,
              const std::vector<SkillStep>& steps) {
  if (!plan.feasible) return false;
  const Verification v = verify_plan(setup.oracle(), setup.cell().layout().geometry,
                                     plan_start_pose(setup.cell(), plan), start, steps);
  return v.ok && v.final_cube.is_solved() && v.turns_made == plan.moves;
}

}  // namespace

Eigen::Isometry3d plan_start_pose(const PlanningCell& cell, const ManipulationPlan& plan) {
  if (plan.initial.count == 0) return cell.T_world_cube(cell.start_placement());
  return cell.T_world_cube(cell.state(plan.initial.ops[0].to_state).placement);
}

nlohmann::json run_plan_benchmark(const PlannerSetup& setup, const PlanBenchOptions& options) {
  cube::TwoPhaseSolver solver;
  std::vector<double> ratio, gain_s, gain_pct, planning_ms, optimal_s, fixed_s, turns, closures;
  int feasible = 0, fixed_feasible = 0, solved = 0;
  RegraspCounts kinds;
  for (int i = 0; i < options.states; ++i) {
    const cube::CubieCube start = cube::random_cube(options.seed + static_cast<std::uint64_t>(i));
    PlanRequest request;
    request.cube = start;
    request.alternatives = options.alternatives;
    const PlanResult r = make_plan(setup, solver, request);
    const ManipulationPlan fixed = plan_fixed(setup.cell(), r.shortest);
    const bool ok = verified(setup, start, r.plan, r.steps);
    const bool fixed_ok = verified(setup, start, fixed, to_skills(setup.cell(), fixed));
    feasible += ok ? 1 : 0;
    fixed_feasible += fixed_ok ? 1 : 0;
    solved += ok && cube::solves(start, r.plan.moves) ? 1 : 0;
    planning_ms.push_back(r.planning_ms);
    if (!ok || !fixed_ok) continue;
    ratio.push_back(r.plan.estimated_time_s / fixed.estimated_time_s);
    gain_s.push_back(r.shortest_time_s - r.plan.estimated_time_s);
    gain_pct.push_back(100.0 * (r.shortest_time_s - r.plan.estimated_time_s) / r.shortest_time_s);
    optimal_s.push_back(r.plan.estimated_time_s);
    fixed_s.push_back(fixed.estimated_time_s);
    turns.push_back(static_cast<double>(r.plan.moves.size()));
    closures.push_back(r.plan.gripper_closures());
    const RegraspCounts k = r.plan.regrasps(setup.cell());
    kinds.full += k.full, kinds.slide += k.slide, kinds.transfer += k.transfer,
        kinds.handover += k.handover;
  }
  const double n = std::max(1, options.states);
  const double t = std::max(1.0, std::accumulate(turns.begin(), turns.end(), 0.0));
  return {{"states", options.states},
          {"seed", options.seed},
          {"alternatives", options.alternatives},
          {"feasible_pct", 100.0 * feasible / n},
          {"fixed_feasible_pct", 100.0 * fixed_feasible / n},
          {"solved_pct", 100.0 * solved / n},
          {"time_ratio_vs_fixed", distribution(ratio)},
          {"estimated_time_s", distribution(optimal_s)},
          {"fixed_time_s", distribution(fixed_s)},
          {"co_optimization_gain_s", distribution(gain_s)},
          {"co_optimization_gain_pct", distribution(gain_pct)},
          {"planning_time_ms", distribution(planning_ms)},
          {"turns", distribution(turns)},
          {"gripper_closures", distribution(closures)},
          {"regrasps_per_turn",
           {{"full", kinds.full / t},
            {"slide", kinds.slide / t},
            {"transfer", kinds.transfer / t},
            {"handover", kinds.handover / t}}}};
}

}  // namespace bimanip::task
