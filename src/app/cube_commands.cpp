// Cube sub-commands: `apply` (moves on a facelet string) and `scramble` (random states).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"

namespace bimanip::app {
namespace {

using cube::CubieCube;

// The columns `scramble` prints for each state, tab-separated; add one entry to add a column
// (the scramble sequence, once the solver exists: format_moves(inverse(solve(state)))).
const std::vector<std::function<std::string(const CubieCube&)>>& scramble_columns() {
  static const std::vector<std::function<std::string(const CubieCube&)>> columns{
      [](const CubieCube& c) { return cube::to_facelets(c); },
  };
  return columns;
}

std::string scramble_line(const CubieCube& state) {
  std::string line;
  for (const auto& column : scramble_columns()) {
    if (!line.empty()) line += '\t';
    line += column(state);
  }
  return line;
}

void add_apply(CLI::App& app) {
  auto* sub = app.add_subcommand("apply",
                                 "Apply moves (Singmaster notation) to a cube and print "
                                 "its 54 facelets");
  auto moves = std::make_shared<std::string>();
  auto start = std::make_shared<std::string>();
  sub->add_option("moves", *moves, "Moves, e.g. \"R U R' U'\" (slices, wide moves, rotations too)")
      ->required();
  sub->add_option("--to", *start, "Start from this facelet string (URFDLB order; default solved)");
  on_run(sub, [moves, start] {
    cube::FaceletCube c = start->empty() ? cube::FaceletCube() : cube::FaceletCube::parse(*start);
    cube::apply_moves(c, cube::parse_moves(*moves));
    std::cout << c.str() << '\n';
    return 0;
  });
}

void add_scramble(CLI::App& app) {
  auto* sub = app.add_subcommand("scramble",
                                 "Print uniformly random cube states, one facelet "
                                 "string per line");
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  auto count = std::make_shared<unsigned>(1);
  sub->add_option("--seed", *seed, "Random seed (default: drawn at random and printed to stderr)");
  sub->add_option("--count", *count, "Number of states")->check(CLI::Range(1u, 10000000u));
  on_run(sub, [seed, count] {
    const std::uint64_t s = seed->has_value() ? **seed : std::random_device{}();
    if (!seed->has_value()) std::cerr << "seed " << s << '\n';
    std::mt19937_64 rng(s);
    for (unsigned i = 0; i < *count; ++i)
      std::cout << scramble_line(cube::random_cube(rng)) << '\n';
    return 0;
  });
}

}  // namespace

void add_cube_commands(CLI::App& app) {
  add_apply(app);
  add_scramble(app);
}

}  // namespace bimanip::app
