// `bimanip plan`: face turns (given, or solved from facelets) to a two-arm skill plan.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/task/plan_benchmark.hpp"
#include "bimanip/task/plan_output.hpp"
#include "bimanip/task/plan_request.hpp"

namespace bimanip::app {
namespace {

struct PlanArgs {
  std::string facelets;
  std::string moves;
  std::string cell_path;
  std::string planner_path;
  task::PlanRequest request;
  bool json = false;
};

int run_plan(const PlanArgs& args) {
  if (args.facelets.empty() == args.moves.empty())
    throw std::invalid_argument("give either --facelets S or --moves \"R U ...\"");
  task::PlanRequest request = args.request;
  if (!args.facelets.empty())
    request.cube = cube::parse_facelets(args.facelets);
  else
    request.moves = cube::parse_face_turns(args.moves);
  const auto setup = task::PlannerSetup::load(args.cell_path, args.planner_path);
  cube::TwoPhaseSolver solver;
  const task::PlanResult r = task::make_plan(*setup, solver, request);
  const double saving = r.shortest_time_s - r.chosen_time_s;
  if (args.json) {
    nlohmann::json j = task::plan_to_json(setup->cell(), r.plan, r.steps);
    j["planning_time_ms"] = r.planning_ms;
    j["solver_time_ms"] = r.solver_ms;
    j["co_optimization"] = {{"candidates", r.candidates},
                            {"chosen", r.chosen},
                            {"shortest_moves", cube::format_moves(r.shortest)},
                            {"shortest_time_s", r.shortest_time_s},
                            {"saving_s", saving}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << task::plan_table(setup->cell(), r.plan, r.steps);
    std::cout << fmt::format("planning time {:.1f} ms (solver {:.1f} ms)", r.planning_ms,
                             r.solver_ms);
    if (r.candidates > 1)
      std::cout << fmt::format(
          "; co-optimization: solution {} of {} chosen, {:.2f} s faster than the shortest ({} "
          "turns)",
          r.chosen + 1, r.candidates, saving, r.shortest.size());
    std::cout << '\n';
  }
  if (!r.plan.feasible) {
    std::cerr << "error: infeasible: " << r.plan.reason << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

void add_plan_commands(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "plan", "Plan the two-arm skills (grasps, turns, re-grasps) that make a face-turn sequence");
  auto args = std::make_shared<PlanArgs>();
  sub->add_option("--facelets", args->facelets,
                  "The cube's 54 facelets (URFDLB): solve it, then plan");
  sub->add_option("--moves", args->moves, "Face turns to plan, e.g. \"R U2 F'\"");
  sub->add_option("--strategy", args->request.strategy,
                  "optimal (default) or fixed (the original rule)")
      ->check(CLI::IsMember({"optimal", "fixed"}));
  sub->add_option("--alternatives", args->request.alternatives,
                  "Solver solutions compared for the fastest robot execution (default 8)")
      ->check(CLI::Range(1, 200));
  sub->add_option("--cell", args->cell_path, "Cell file (default config/cell.yaml)");
  sub->add_option("--planner-config", args->planner_path,
                  "Planner file (default config/task.yaml)");
  sub->add_flag("--json", args->json, "Print the plan as JSON (docs/plan-schema.md)");
  on_run(sub, [args] { return run_plan(*args); });

  auto* bench = bench_command(app)->add_subcommand(
      "plan",
      "Plan random cube states: feasibility, robot time vs the fixed rule, co-optimization gain");
  auto options = std::make_shared<task::PlanBenchOptions>();
  auto json = std::make_shared<bool>(false);
  bench->add_option("--states", options->states, "Random cube states (default 100)")
      ->check(CLI::Range(1, 100000));
  bench->add_option("--seed", options->seed, "Seed of the first state (default 1)");
  bench
      ->add_option("--alternatives", options->alternatives, "Solver solutions compared (default 8)")
      ->check(CLI::Range(1, 200));
  bench->add_flag("--json", *json, "Print the figures as JSON");
  on_run(bench, [options, json] {
    const auto setup = task::PlannerSetup::load();
    const nlohmann::json figures = task::run_plan_benchmark(*setup, *options);
    if (*json) {
      std::cout << figures.dump(2) << '\n';
      return 0;
    }
    const auto& r = figures["time_ratio_vs_fixed"];
    const auto& p = figures["planning_time_ms"];
    std::cout << fmt::format("{} states: feasible {}%, solved {}%, fixed rule feasible {}%\n",
                             options->states, figures["feasible_pct"].get<double>(),
                             figures["solved_pct"].get<double>(),
                             figures["fixed_feasible_pct"].get<double>());
    if (!r.is_null())
      std::cout << fmt::format(
          "robot time / fixed rule: mean {:.3f}, median {:.3f}, p10 {:.3f}, p90 {:.3f}\n",
          r["mean"].get<double>(), r["median"].get<double>(), r["p10"].get<double>(),
          r["p90"].get<double>());
    if (const auto& f = figures["floor_ratio_vs_fixed"]; !f.is_null())
      std::cout << fmt::format(
          "model floors / fixed rule (no plan can beat them): gripper times only {:.3f}, every "
          "transition at its cheapest {:.3f}\n",
          f["mean"].get<double>(),
          figures["transition_floor_ratio_vs_fixed"]["mean"].get<double>());
    std::cout << fmt::format("co-optimization gain: mean {:.2f} s ({:.2f}%)\n",
                             figures["co_optimization_gain_s"]["mean"].get<double>(),
                             figures["co_optimization_gain_pct"]["mean"].get<double>());
    std::cout << fmt::format(
        "planning time: median {:.1f} ms, p90 {:.1f} ms wall; CPU median {:.1f} ms (solver "
        "included); tables built once in {:.0f} ms\n",
        p["median"].get<double>(), p["p90"].get<double>(),
        figures["planning_cpu_time_ms"]["median"].get<double>(),
        figures["precompute_ms"].get<double>());
    return 0;
  });
}

}  // namespace bimanip::app
