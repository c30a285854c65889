#pragma once
// The solver figures of issue 2, measured on seeded uniformly random states with the tables
// already loaded and every solution verified: first-solution time, the curve of mean length
// against time budget, budget overruns, table size/build/load times, optimal-mode times.
// Shared by `bimanip bench solver` and bench/bench_solver.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bimanip::cube {

struct SolverBenchmarkConfig {
  int states = 1000;  // random states for the first-solution and budget runs
  std::uint64_t seed = 1;
  std::vector<double> budgets_ms{1, 2, 5, 10, 20, 50, 100};
  int first_max_length = 21;        // "first solution of at most N moves"
  int optimal_states = 0;           // random states solved in optimal mode (slow)
  int optimal_scramble_length = 0;  // >0: optimal states are random scrambles of this length
  double optimal_time_limit_ms = 60000;
  bool measure_build = true;  // time a fresh table build (about 5 s)
};

struct BudgetPoint {
  double budget_ms = 0;
  int states = 0;
  int unsolved = 0;  // no solution within the budget
  double mean_length = 0;
  double mean_ms = 0;
  double max_overrun_ms = 0;  // largest elapsed - budget
};

struct SolverBenchmarkResult {
  std::size_t table_bytes = 0;
  double build_ms = -1;
  double load_ms = 0;
  double first_median_ms = 0, first_p99_ms = 0, first_mean_ms = 0, first_mean_length = 0;
  std::vector<BudgetPoint> curve;
  int optimal_solved = 0, optimal_timed_out = 0;
  double optimal_mean_length = 0, optimal_mean_ms = 0, optimal_max_ms = 0;
  int verified = 0;          // solutions checked by applying them
  std::string load_average;  // /proc/loadavg at the start: the machine was shared or not
};

SolverBenchmarkResult run_solver_benchmark(const SolverBenchmarkConfig& config);
nlohmann::json to_json(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& result);
std::string to_text(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& result);

}  // namespace bimanip::cube
