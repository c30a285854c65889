// `bimanip run`, the provisional main job until the simulated cell exists: scramble a random
// cube, print it, solve it, print the solution and verify it (exit 0 only if it solves).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::app {

void add_run_command(CLI::App& app) {
  auto* sub =
      app.add_subcommand("run", "Main job (provisional): scramble a random cube, solve it, verify");
  auto seed = std::make_shared<std::uint64_t>(2026);
  auto time_limit = std::make_shared<double>(100);
  sub->add_option("--seed", *seed, "Seed of the random cube (default 2026)");
  sub->add_option("--time-limit", *time_limit, "Solver budget in ms (default 100)")
      ->check(CLI::PositiveNumber);
  on_run(sub, [seed, time_limit] {
    const cube::CubieCube scrambled = cube::random_cube(*seed);
    std::cout << "cube:     " << cube::to_facelets(scrambled) << '\n';
    cube::SolveOptions options;
    options.time_limit_ms = *time_limit;
    const cube::Solution s = cube::TwoPhaseSolver().solve(scrambled, options);
    std::cout << "solution: " << cube::format_moves(s.turns) << "  (" << s.turns.size()
              << " moves, " << s.elapsed_ms << " ms)\n";
    // Verified independently of the solver: through the facelet level.
    cube::FaceletCube check(scrambled);
    for (cube::FaceTurn t : s.turns) cube::apply(check, cube::to_move(t));
    const bool solved = check == cube::FaceletCube();
    std::cout << (solved ? "verified: the solution solves the cube\n"
                         : "FAILED: the solution does not solve the cube\n");
    return solved ? 0 : 1;
  });
}

}  // namespace bimanip::app
