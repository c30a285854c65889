#include "bimanip/task/plan_benchmark.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <numeric>
#include <vector>

#include "bimanip/cube/random_cube.hpp"
#include "bimanip/task/cube_orientation.hpp"
#include "bimanip/task/fixed_rule_planner.hpp"
#include "bimanip/task/plan_request.hpp"
#include "bimanip/task/plan_verifier.hpp"
#include "bimanip/task/time_split.hpp"
#include "bimanip/task/turn_graph.hpp"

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

// Lower bounds under the robot time of any plan in this cell's model, from per-turn minima
// computed once: the cheapest way the graph knows to make each turn, to take the first grasps
// into a node of each face, and to get from any node of one face to any of another.
class Floors {
 public:
  explicit Floors(const PlanningCell& cell) : cell_(cell) {
    const TurnGraph& g = cell.graph();
    for (int f = 0; f < cube::kFaces; ++f) {
      const auto face = static_cast<cube::Face>(f);
      const auto& nodes = g.nodes(face);
      for (int q = 1; q <= 3; ++q)
        for (std::size_t i = 0; i < nodes.size(); ++i)
          for (const auto& e : g.turns(face, static_cast<int>(i), q))
            turn_[static_cast<std::size_t>(f * 3 + q - 1)] =
                std::min(turn_[static_cast<std::size_t>(f * 3 + q - 1)], e.option.cost_s);
      if (nodes.empty()) continue;
      const auto& first = g.initial(face);
      initial_[static_cast<std::size_t>(f)] = *std::min_element(first.begin(), first.end());
      for (int h = 0; h < cube::kFaces; ++h) {
        const auto& m = g.transitions(face, static_cast<cube::Face>(h));
        if (!m.empty())
          transition_[static_cast<std::size_t>(f * 6 + h)] = *std::min_element(m.begin(), m.end());
      }
    }
  }

  // Joint motions aside: every turn at its cheapest; between turns both grippers must change
  // grasp (on another axis each a release, retract, approach and grasp; on the same axis at
  // least an open, a slide and a close); first grasps and the final release.
  [[nodiscard]] double gripper_floor(const std::vector<cube::FaceTurn>& moves) const {
    const auto& t = cell_.motion().times();
    const double regrasp = t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
    const double slide =
        t.gripper_open_s + std::min(t.slide_s, t.retract_s + t.approach_s) + t.gripper_close_s;
    double floor = 2 * (t.approach_s + t.gripper_close_s) + release_s();
    for (std::size_t k = 0; k < moves.size(); ++k) {
      floor += turn(moves[k]);
      if (k == 0 || moves[k].face == moves[k - 1].face) continue;
      floor += 2 * (moves[k].face == opposite(moves[k - 1].face) ? slide : regrasp);
    }
    return floor;
  }

  // Joint motions included: every turn and every transition at the cheapest the model has for
  // its faces, as if each could start from the best node (the plan must chain them).
  [[nodiscard]] double transition_floor(const std::vector<cube::FaceTurn>& moves) const {
    if (moves.empty()) return 0.0;
    double floor = initial_[static_cast<std::size_t>(moves[0].face)] + release_s();
    for (std::size_t k = 0; k < moves.size(); ++k) {
      floor += turn(moves[k]);
      if (k > 0)
        floor += transition_[static_cast<std::size_t>(moves[k - 1].face) * 6 +
                             static_cast<std::size_t>(moves[k].face)];
    }
    return floor;
  }

 private:
  // Both arms open and retract at once at the end.
  [[nodiscard]] double release_s() const {
    const auto& t = cell_.motion().times();
    return t.gripper_open_s + t.retract_s;
  }
  [[nodiscard]] double turn(cube::FaceTurn m) const {
    return turn_[static_cast<std::size_t>(m.face) * 3 + m.quarter_turns - 1];
  }
  const PlanningCell& cell_;
  std::array<double, 18> turn_ = filled<18>();
  std::array<double, 6> initial_ = filled<6>();
  std::array<double, 36> transition_ = filled<36>();
  template <std::size_t N>
  static std::array<double, N> filled() {
    std::array<double, N> a{};
    a.fill(kNoPath);
    return a;
  }
};

// Mean seconds per plan of each part of the robot time (time_split), summed over the plans.
struct SplitSum {
  TimeSplit sum;
  int plans = 0;
  void add(const TimeSplit& s) {
    sum.gripper_s += s.gripper_s;
    sum.arm_motion_s += s.arm_motion_s;
    sum.turn_motion_s += s.turn_motion_s;
    sum.turn_overhead_s += s.turn_overhead_s;
    ++plans;
  }
  [[nodiscard]] nlohmann::json json() const {
    const double n = std::max(1, plans);
    return {{"gripper_s", sum.gripper_s / n},
            {"arm_motion_s", sum.arm_motion_s / n},
            {"turn_motion_s", sum.turn_motion_s / n},
            {"turn_overhead_s", sum.turn_overhead_s / n}};
  }
};

}  // namespace

Eigen::Isometry3d plan_start_pose(const PlanningCell& cell, const ManipulationPlan& plan) {
  if (plan.initial.count == 0) return cell.T_world_cube(cell.start_placement());
  return cell.T_world_cube(cell.state(plan.initial.ops[0].to_state).placement);
}

nlohmann::json run_plan_benchmark(const PlannerSetup& setup, const PlanBenchOptions& options) {
  // The per-cell tables are built once, before the clock runs for any state: their cost is
  // reported on its own (precompute_ms), not spread over the first plans.
  const auto t0 = std::chrono::steady_clock::now();
  setup.cell().graph().precompute();
  const double precompute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const Floors floors(setup.cell());
  cube::TwoPhaseSolver solver;
  std::vector<double> candidates, solver_ms, floor_ratio, optimal_vs_floor, transition_floor_ratio,
      optimal_vs_transition_floor;
  std::vector<double> ratio, gain_s, gain_pct, planning_ms, planning_cpu_ms, optimal_s, fixed_s,
      turns, closures;
  int feasible = 0, fixed_feasible = 0, solved = 0;
  RegraspCounts kinds;
  SplitSum split_optimal, split_fixed;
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
    planning_cpu_ms.push_back(r.planning_cpu_ms);
    solver_ms.push_back(r.solver_ms);
    candidates.push_back(r.candidates);
    if (!ok || !fixed_ok) continue;
    ratio.push_back(r.plan.estimated_time_s / fixed.estimated_time_s);
    const double floor = floors.gripper_floor(r.plan.moves);
    floor_ratio.push_back(floor / fixed.estimated_time_s);
    const double transition_floor = floors.transition_floor(r.plan.moves);
    transition_floor_ratio.push_back(transition_floor / fixed.estimated_time_s);
    optimal_vs_transition_floor.push_back(r.plan.estimated_time_s / transition_floor);
    optimal_vs_floor.push_back(r.plan.estimated_time_s / floor);
    gain_s.push_back(r.shortest_time_s - r.plan.estimated_time_s);
    gain_pct.push_back(100.0 * (r.shortest_time_s - r.plan.estimated_time_s) / r.shortest_time_s);
    optimal_s.push_back(r.plan.estimated_time_s);
    fixed_s.push_back(fixed.estimated_time_s);
    turns.push_back(static_cast<double>(r.plan.moves.size()));
    closures.push_back(r.plan.gripper_closures());
    split_optimal.add(time_split(setup.cell(), r.plan));
    split_fixed.add(time_split(setup.cell(), fixed));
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
          {"floor_ratio_vs_fixed", distribution(floor_ratio)},
          {"time_vs_floor", distribution(optimal_vs_floor)},
          {"transition_floor_ratio_vs_fixed", distribution(transition_floor_ratio)},
          {"time_vs_transition_floor", distribution(optimal_vs_transition_floor)},
          {"estimated_time_s", distribution(optimal_s)},
          {"fixed_time_s", distribution(fixed_s)},
          {"time_split_s", {{"optimal", split_optimal.json()}, {"fixed", split_fixed.json()}}},
          {"co_optimization_gain_s", distribution(gain_s)},
          {"co_optimization_gain_pct", distribution(gain_pct)},
          {"precompute_ms", precompute_ms},
          {"planning_time_ms", distribution(planning_ms)},
          {"planning_cpu_time_ms", distribution(planning_cpu_ms)},
          {"solver_time_ms", distribution(solver_ms)},
          {"candidates_planned", distribution(candidates)},
          {"turns", distribution(turns)},
          {"gripper_closures", distribution(closures)},
          {"regrasps_per_turn",
           {{"full", kinds.full / t},
            {"slide", kinds.slide / t},
            {"transfer", kinds.transfer / t},
            {"handover", kinds.handover / t}}}};
}

}  // namespace bimanip::task
