// Planning sub-commands: `bench reach` (collision-free joint paths in the cell's planning scene).

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "bimanip/common/clock.hpp"
#include "bimanip/planning/reach_benchmark.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::app {

void add_planning_commands(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "reach",
      "Plan random start/goal pairs of arm1 around the cube (RRT-Connect in the MuJoCo planning "
      "scene, arm2 an obstacle): success, planning time, path length, a dense re-check of every "
      "path (one core)");
  auto o = std::make_shared<planning::ReachBenchmarkOptions>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("--pairs", o->pairs, "start/goal pairs")->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", o->seed, "seed of the poses and of the planner");
  sub->add_option("--max-checks", o->max_checks, "planning budget per pair (collision checks)")
      ->check(CLI::Range(1LL, 1000000000LL));
  sub->add_option("--timeout", o->timeout_s, "wall-clock cap per pair (s)")
      ->check(CLI::Range(0.001, 60.0));
  sub->add_flag("--json", *json, "print JSON");
  on_run(sub, [o, json] {
    const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
    const double cpu0 = common::process_cpu_s();
    const planning::ReachBenchmarkResult r = planning::run_reach_benchmark(model, *o);
    const double cpu_s = common::process_cpu_s() - cpu0;
    const nlohmann::json j{{"pairs", r.pairs},
                           {"solved", r.solved},
                           {"success_rate", r.pairs > 0 ? double(r.solved) / r.pairs : 0.0},
                           {"direct", r.direct},
                           {"dense_check_collisions", r.dense_check_collisions},
                           {"planning_median_ms", r.median_ms},
                           {"planning_p99_ms", r.p99_ms},
                           {"planning_max_ms", r.max_ms},
                           {"rrt_connect_median_ms", r.planned_median_ms},
                           {"rrt_connect_p99_ms", r.planned_p99_ms},
                           {"mean_path_length_rad", r.mean_length_rad},
                           {"mean_via_points", r.mean_via_points},
                           {"mean_collision_checks", r.mean_checks},
                           {"max_collision_checks", r.max_checks},
                           {"tool_poses_sampled", r.poses_sampled},
                           {"cpu_s", cpu_s},
                           {"failures", r.failures}};
    if (*json) {
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << "reach: " << r.solved << " of " << r.pairs << " pairs planned (" << r.direct
                << " by the straight line), " << r.dense_check_collisions
                << " paths colliding under the dense re-check\n"
                << "planning time: median " << r.median_ms << " ms, p99 " << r.p99_ms << " ms, max "
                << r.max_ms << " ms; RRT-Connect requests median " << r.planned_median_ms
                << " ms, p99 " << r.planned_p99_ms << " ms\n"
                << "paths: mean length " << r.mean_length_rad << " rad, " << r.mean_via_points
                << " via-points; " << r.mean_checks << " collision checks per request (at most "
                << r.max_checks << ")\n";
      for (const auto& f : r.failures) std::cout << "  failed " << f << '\n';
    }
    return r.dense_check_collisions > 0 ? 3 : 0;
  });
}

}  // namespace bimanip::app
