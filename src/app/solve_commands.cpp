// Solver sub-commands: `solve` (one facelet string or a batch file) and `bench solver`.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "bimanip/cube/cube_error.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/solver_benchmark.hpp"
#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::app {
namespace {

// The API default is 10 ms; the command defaults to 100 ms so that the rare state whose first
// solution takes longer (p99 ~25 ms of CPU) is still solved rather than reported as timed out.
constexpr double kDefaultTimeLimitMs = 100;
constexpr double kDefaultOptimalTimeLimitMs = 300000;  // a hard random cube: ~1 min on 2 cores

int default_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct SolveArgs {
  std::string facelets;
  std::string batch;
  int max_length = 21;
  std::optional<double> time_limit_ms;
  bool optimal = false;
  std::string optimal_table = "auto";
  int threads = default_threads();

  [[nodiscard]] cube::SolveOptions options() const {
    cube::SolveOptions o;
    o.max_length = max_length;
    o.optimal = optimal;
    o.threads = threads;
    o.optimal_table = cube::parse_optimal_table_use(optimal_table);
    o.time_limit_ms =
        time_limit_ms.value_or(optimal ? kDefaultOptimalTimeLimitMs : kDefaultTimeLimitMs);
    return o;
  }
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// One result line per cube line of the file; every line is validated before any is solved.
int solve_batch(const SolveArgs& args) {
  std::ifstream in(args.batch);
  if (!in) throw std::runtime_error("cannot read batch file '" + args.batch + "'");
  struct Line {
    int number;
    std::optional<cube::CubieCube> cube;
    std::string error;
  };
  std::vector<Line> lines;
  int number = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++number;
    // Only leading/trailing whitespace is forgiven; a space inside the string is an error.
    const std::string text = trim(raw);
    if (text.empty() || text.front() == '#') continue;
    Line line{number, std::nullopt, ""};
    try {
      line.cube = cube::parse_facelets(text);
    } catch (const cube::CubeError& e) {
      line.error = "line " + std::to_string(number) + ": " + e.what();
    }
    lines.push_back(std::move(line));
  }
  cube::TwoPhaseSolver solver;
  const cube::SolveOptions options = args.options();
  bool all_ok = true;
  for (const Line& line : lines) {
    if (!line.cube) {
      std::cout << "error: " << line.error << '\n';
      all_ok = false;
      continue;
    }
    try {
      std::cout << cube::format_moves(solver.solve(*line.cube, options).turns) << '\n';
    } catch (const cube::SolveError& e) {
      std::cout << "error: line " << line.number << ": " << e.what() << '\n';
      all_ok = false;
    }
  }
  return all_ok ? 0 : 1;
}

void add_solve(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "solve", "Solve a cube given as 54 facelets (URFDLB order); prints the moves");
  auto args = std::make_shared<SolveArgs>();
  sub->add_option("facelets", args->facelets,
                  "The cube's 54 facelets, e.g. from `bimanip scramble`");
  sub->add_option("--batch", args->batch,
                  "Solve every line of FILE (blank lines and # comments skipped)");
  sub->add_option("--max-length", args->max_length, "Longest solution accepted (half-turn metric)")
      ->check(CLI::Range(0, 31));
  sub->add_option("--time-limit", args->time_limit_ms,
                  "Time budget per cube in ms (default 100, or 300000 with --optimal)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--optimal", args->optimal, "Fewest moves (IDA*; may take seconds or more)");
  sub->add_option("--optimal-table", args->optimal_table,
                  "Optimal mode's 4.9 GB table: auto (use it if cached), build (build it once, "
                  "minutes, and cache it), off")
      ->check(CLI::IsMember({"auto", "build", "off"}));
  sub->add_option("--threads", args->threads,
                  "Optimal mode's search threads (default: all cores; same answer for any count)")
      ->check(CLI::Range(1, 1024));
  on_run(sub, [args] {
    if (args->batch.empty() == args->facelets.empty()) {
      throw std::runtime_error("give either FACELETS or --batch FILE");
    }
    if (!args->batch.empty()) return solve_batch(*args);
    const cube::CubieCube c = cube::parse_facelets(args->facelets);
    cube::TwoPhaseSolver solver;
    std::cout << cube::format_moves(solver.solve(c, args->options()).turns) << '\n';
    return 0;
  });
}

std::vector<double> parse_budgets(const std::string& text) {
  std::vector<double> budgets;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(v > 0))
      throw std::runtime_error("--budgets: '" + item + "' is not a positive number");
    budgets.push_back(v);
  }
  return budgets;
}

void add_bench_solver(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand("solver", "Two-phase and optimal solver figures");
  auto config = std::make_shared<cube::SolverBenchmarkConfig>();
  auto budgets = std::make_shared<std::string>("1,2,5,10,20,50,100,200,500,1000");
  auto json = std::make_shared<bool>(false);
  auto no_build = std::make_shared<bool>(false);
  sub->add_option("--states", config->states, "Random states (default 1000)")
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--seed", config->seed, "Seed of the random states");
  sub->add_option("--budgets", *budgets, "Comma-separated time budgets in ms");
  sub->add_option("--first-max-length", config->first_max_length,
                  "Length of the 'first solution' figure");
  sub->add_option("--optimal-states", config->optimal_states, "States solved in optimal mode too");
  sub->add_option("--optimal-scramble-length", config->optimal_scramble_length,
                  "Optimal-mode states are random scrambles of this length (0: uniform random)");
  sub->add_option("--optimal-time-limit", config->optimal_time_limit_ms,
                  "Optimal-mode budget per state (ms)");
  sub->add_option("--optimal-table", config->optimal_table,
                  "Optimal mode's large table: auto (if cached), build (if missing), off")
      ->check(CLI::IsMember({"auto", "build", "off"}));
  sub->add_option("--optimal-threads", config->optimal_threads,
                  "Optimal mode's search threads (default 1)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--long-budget-states", config->long_budget_states,
                  "States for budgets over 100 ms (default 100)")
      ->check(CLI::Range(1, 10000000));
  sub->add_flag(
      "--cpu-budget", config->cpu_budget,
      "Budgets count the solving thread's CPU time, not wall-clock time (shared machine)");
  sub->add_flag("--no-build", *no_build, "Skip timing a fresh table build");
  sub->add_flag("--json", *json, "Print one JSON object");
  on_run(sub, [config, budgets, json, no_build] {
    config->budgets_ms = parse_budgets(*budgets);
    config->measure_build = !*no_build;
    const cube::SolverBenchmarkResult r = cube::run_solver_benchmark(*config);
    if (*json) {
      std::cout << cube::to_json(*config, r).dump() << '\n';
    } else {
      std::cout << cube::to_text(*config, r);
    }
    return 0;
  });
}

}  // namespace

void add_solve_commands(CLI::App& app) {
  add_solve(app);
  add_bench_solver(app);
}

}  // namespace bimanip::app
