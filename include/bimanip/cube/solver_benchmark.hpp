#pragma once
// The solver figures (docs/benchmarks.md), measured on seeded uniformly random states with the
// tables already loaded and every solution verified: first-solution time, the curve of mean
// length against time budget, budget overruns, table size/build/load times, optimal-mode times.
// Shared by `bimanip bench solver` and bench/bench_solver.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::cube {

struct SolverBenchmarkConfig {
  int states = 1000;  // random states for the first-solution and budget runs
  std::uint64_t seed = 1;
  std::vector<double> budgets_ms{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
  int long_budget_states = 100;  // budgets over 100 ms run on the first this many states only
  // Budgets in the solving thread's CPU time instead of wall-clock time (shared machine).
  bool cpu_budget = false;
  int first_max_length = 21;        // "first solution of at most N moves"
  int optimal_states = 0;           // random states solved in optimal mode (slow)
  int optimal_scramble_length = 0;  // >0: optimal states are random scrambles of this length
  double optimal_time_limit_ms = 60000;
  int optimal_threads = 1;  // optimal mode's search threads (its CPU figures count all of them)
  // The optimal solver's large table: used if cached (default), built if missing, or not used.
  std::string optimal_table = "auto";  // auto | build | off
  bool measure_build = true;           // time a fresh table build (about 5 s)
};

struct BudgetPoint {
  double budget_ms = 0;
  int states = 0;
  int unsolved = 0;  // no solution within the budget
  double mean_length = 0;
  double mean_ms = 0;
  double mean_cpu_ms =
      0;  // CPU time of the solving thread (below mean_ms when the machine is shared)
  double max_overrun_ms = 0;      // largest elapsed - budget (wall clock)
  double max_cpu_overrun_ms = 0;  // largest thread CPU time - budget
};

struct SolverBenchmarkResult {
  std::size_t table_bytes = 0;
  double build_ms = -1, build_cpu_ms = -1;
  double load_ms = 0, load_cpu_ms = 0;
  double first_median_ms = 0, first_p99_ms = 0, first_mean_ms = 0, first_mean_length = 0;
  // The same in CPU time of the solving thread: what the figure would be on an idle machine.
  double first_cpu_median_ms = 0, first_cpu_p99_ms = 0;
  std::vector<BudgetPoint> curve;
  int optimal_solved = 0, optimal_timed_out = 0;
  double optimal_mean_length = 0, optimal_mean_ms = 0, optimal_max_ms = 0;
  double optimal_mean_cpu_ms = 0, optimal_max_cpu_ms = 0;
  double optimal_mean_nodes = 0, optimal_nodes_per_s = 0;
  // The large table, if used: size, and how it was obtained (load or build time).
  bool optimal_large_table = false;
  std::size_t optimal_table_bytes = 0;
  double optimal_table_load_ms = 0, optimal_table_build_ms = 0;
  // Every state: length, time, nodes (-1 length: timed out).
  struct OptimalRun {
    int length = -1;
    double ms = 0, cpu_ms = 0;
    long long nodes = 0;
  };
  std::vector<OptimalRun> optimal_runs;
  int verified = 0;          // solutions checked by applying them
  std::string load_average;  // /proc/loadavg at the start: the machine was shared or not
};

SolverBenchmarkResult run_solver_benchmark(const SolverBenchmarkConfig& config);
// "auto" | "build" | "off" as the option; throws std::invalid_argument on anything else.
OptimalTableUse parse_optimal_table_use(const std::string& text);
nlohmann::json to_json(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& result);
std::string to_text(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& result);

}  // namespace bimanip::cube
