// `bimanip run`, the main job: on the simulated cell, localize the scrambled cube, identify it,
// solve it, plan the two-arm skills and execute them physically (app/sim_run.cpp).
// `--symbolic` keeps the first job: scramble a random cube, solve it, verify it symbolically.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/sim_run.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::app {
namespace {

int run_symbolic(std::uint64_t seed, double time_limit_ms) {
  const cube::CubieCube scrambled = cube::random_cube(seed);
  std::cout << "cube:     " << cube::to_facelets(scrambled) << '\n';
  cube::SolveOptions options;
  options.time_limit_ms = time_limit_ms;
  const cube::Solution s = cube::TwoPhaseSolver().solve(scrambled, options);
  std::cout << "solution: " << cube::format_moves(s.turns) << "  (" << s.turns.size() << " moves, "
            << s.elapsed_ms << " ms)\n";
  // Verified independently of the solver: through the facelet level.
  cube::FaceletCube check(scrambled);
  for (cube::FaceTurn t : s.turns) cube::apply(check, cube::to_move(t));
  const bool solved = check == cube::FaceletCube();
  std::cout << (solved ? "verified: the solution solves the cube\n"
                       : "FAILED: the solution does not solve the cube\n");
  return solved ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "run",
      "Main job: the simulated cell localizes, identifies, solves and turns a scrambled cube");
  auto o = std::make_shared<SimRunOptions>();
  auto symbolic = std::make_shared<bool>(false);
  auto time_limit = std::make_shared<double>(100);
  sub->add_option("--seed", o->seed, "Seed of the random cube and the cell's noise (default 2026)");
  sub->add_option("--cell", o->cell_path, "Robot model YAML (default config/cell.yaml)");
  sub->add_option("--config", o->config_path, "Sim config YAML: cube, faults (default nominal)");
  sub->add_option("--faults", o->faults_path,
                  "Sim config YAML laid over --config's, key by key (what it names replaces the "
                  "config's value)");
  sub->add_option("--cube-pose", o->cube_pose,
                  "Where the cube starts: post (on its post at the handling pose, the config's "
                  "default), random (lying on the table at the seed's pose: either arm's side, "
                  "any face down, any yaw) or \"x y z roll pitch yaw\" on the table (m, rad)");
  sub->add_option("--out", o->out_dir, "Output directory (default run-out)");
  sub->add_option("--max-sim-time", o->max_sim_time_s, "Sim-time budget in s (default 900)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-wall-time", o->max_wall_time_s,
                  "Wall-time budget in s: the run fails, named, past it (default: none)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--moves", o->moves,
                  "Execute these face turns instead of solving (the cube starts scrambled by "
                  "their inverse)");
  sub->add_option("--turn-control", o->turn_control,
                  "Turns: position_force (compliant, torque-limited, the paper's) or position "
                  "(rigid baseline)")
      ->check(CLI::IsMember({"position_force", "position"}))
      ->capture_default_str();
  sub->add_option("--strategy", o->strategy,
                  "Manipulation planner: optimal (the fastest plan of the solver's alternatives) "
                  "or fixed (the fixed-rule baseline, on the solver's first solution)")
      ->check(CLI::IsMember({"optimal", "fixed"}))
      ->capture_default_str();
  sub->add_option("--video", o->video_path,
                  "Also write an H.264 video of the run (the whole cell, the cube close up) "
                  "through ffmpeg");
  sub->add_option("--video-speed", o->video_speed,
                  "Sim seconds per second of --video (default 1: real time, 25 frames per sim "
                  "second)")
      ->check(CLI::PositiveNumber);
  auto video_size = std::make_shared<std::string>();
  sub->add_option("--video-size", *video_size,
                  "WxH of --video, even, up to 640x480 (default 640x360; rendering costs about "
                  "its pixel count)");
  sub->add_flag("--no-localize", o->no_localize,
                "Development: skip localize, take the cube at the handling pose (not physical)");
  sub->add_flag("--symbolic", *symbolic,
                "Symbolic job only: scramble, solve, verify (no simulation)");
  sub->add_option("--time-limit", *time_limit, "Solver budget in ms, --symbolic (default 100)")
      ->check(CLI::PositiveNumber);
  on_run(sub, [o, symbolic, time_limit, video_size] {
    o->terminal = isatty(STDOUT_FILENO) == 1;
    if (!video_size->empty() &&
        std::sscanf(video_size->c_str(), "%dx%d", &o->video_width, &o->video_height) != 2)
      throw std::invalid_argument("--video-size '" + *video_size + "': expected WxH, e.g. 640x360");
    return *symbolic ? run_symbolic(o->seed, *time_limit) : run_simulated(*o, std::cout);
  });
}

}  // namespace bimanip::app
