#include "bimanip/cube/solver_benchmark.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <numeric>
#include <random>

#include "bimanip/common/clock.hpp"
#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "cube/coordinates.hpp"
#include "cube/optimal_table.hpp"
#include "cube/solver_tables.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::vector<CubieCube> random_states(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CubieCube> states;
  states.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) states.push_back(random_cube(rng));
  return states;
}

// Random scrambles of exactly `length` canonical moves (for optimal mode in reasonable time).
std::vector<CubieCube> scrambled_states(int n, int length, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CubieCube> states;
  for (int i = 0; i < n; ++i) {
    CubieCube c;
    int last = -1;
    for (int k = 0; k < length;) {
      const int m = static_cast<int>(rng() % kMoves);
      if (!allowed_after(move_face(m), last)) continue;
      c *= move_cube(m);
      last = move_face(m);
      ++k;
    }
    states.push_back(c);
  }
  return states;
}

std::string read_load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a.empty() ? "unknown" : a + " " + b + " " + c;
}

}  // namespace

OptimalTableUse parse_optimal_table_use(const std::string& text) {
  if (text == "auto") return OptimalTableUse::IfCached;
  if (text == "build") return OptimalTableUse::Build;
  if (text == "off") return OptimalTableUse::Off;
  throw std::invalid_argument("optimal table: '" + text + "' is not one of auto, build, off");
}

SolverBenchmarkResult run_solver_benchmark(const SolverBenchmarkConfig& config) {
  SolverBenchmarkResult r;
  r.load_average = read_load_average();
  const SolverTables& tables = solver_tables();  // built or loaded before any clock starts
  r.table_bytes = tables.total_bytes();
  auto t = std::chrono::steady_clock::now();
  double cpu = common::thread_cpu_ms();
  std::string problem;
  const bool loaded = read_table_file(table_cache_file(), &problem).has_value();
  r.load_ms = loaded ? ms_since(t) : -1;
  r.load_cpu_ms = loaded ? common::thread_cpu_ms() - cpu : -1;
  if (config.measure_build) {
    t = std::chrono::steady_clock::now();
    cpu = common::thread_cpu_ms();
    const SolverTables fresh = SolverTables::build();
    r.build_ms = ms_since(t);
    r.build_cpu_ms = common::thread_cpu_ms() - cpu;
  }

  const std::vector<CubieCube> states = random_states(config.states, config.seed);
  TwoPhaseSolver solver(tables);
  std::vector<double> times, cpu_times, lengths;
  for (const CubieCube& c : states) {
    const double cpu0 = common::thread_cpu_ms();
    SolveOptions o;
    o.max_length = config.first_max_length;
    o.target_length = config.first_max_length;
    o.time_limit_ms = 60000;
    const Solution s = solver.solve(c, o);  // verified inside; throws if not
    cpu_times.push_back(common::thread_cpu_ms() - cpu0);
    ++r.verified;
    times.push_back(s.elapsed_ms);
    lengths.push_back(static_cast<double>(s.turns.size()));
  }
  r.first_median_ms = percentile(times, 0.5);
  r.first_p99_ms = percentile(times, 0.99);
  r.first_mean_ms = mean(times);
  r.first_mean_length = mean(lengths);
  r.first_cpu_median_ms = percentile(cpu_times, 0.5);
  r.first_cpu_p99_ms = percentile(cpu_times, 0.99);

  for (double budget : config.budgets_ms) {
    BudgetPoint p;
    p.budget_ms = budget;
    std::vector<double> ls, ts;
    double cpu = 0;
    const std::size_t n =
        budget > 100 ? std::min(states.size(), static_cast<std::size_t>(config.long_budget_states))
                     : states.size();
    for (std::size_t i = 0; i < n; ++i) {
      SolveOptions o;
      o.time_limit_ms = budget;
      o.budget_clock = config.cpu_budget ? BudgetClock::ThreadCpu : BudgetClock::Wall;
      ++p.states;
      const double cpu0 = common::thread_cpu_ms();
      try {
        const Solution s = solver.solve(states[i], o);
        const double used_cpu = common::thread_cpu_ms() - cpu0;
        ++r.verified;
        ls.push_back(static_cast<double>(s.turns.size()));
        ts.push_back(s.elapsed_ms);
        p.max_overrun_ms = std::max(p.max_overrun_ms, s.elapsed_ms - budget);
        p.max_cpu_overrun_ms = std::max(p.max_cpu_overrun_ms, used_cpu - budget);
      } catch (const SolveError&) {
        ++p.unsolved;
      }
      cpu += common::thread_cpu_ms() - cpu0;
    }
    p.mean_cpu_ms = cpu / p.states;
    p.mean_length = mean(ls);
    p.mean_ms = mean(ts);
    r.curve.push_back(p);
  }

  if (config.optimal_states > 0) {
    const std::vector<CubieCube> hard =
        config.optimal_scramble_length > 0
            ? scrambled_states(config.optimal_states, config.optimal_scramble_length, config.seed)
            : random_states(config.optimal_states, config.seed + 1);
    TableLoadReport report;
    const OptimalTable* large =
        optimal_table(parse_optimal_table_use(config.optimal_table), &report);
    r.optimal_large_table = large != nullptr;
    r.optimal_table_bytes = report.bytes;
    r.optimal_table_load_ms = report.load_ms;
    r.optimal_table_build_ms = report.build_ms;
    OptimalSolver optimal(tables, large);
    std::vector<double> ls, ts, cpus, nodes;
    for (const CubieCube& c : hard) {
      SolveOptions o;
      o.optimal = true;
      o.max_length = 20;
      o.time_limit_ms = config.optimal_time_limit_ms;
      o.budget_clock = config.cpu_budget ? BudgetClock::ThreadCpu : BudgetClock::Wall;
      o.threads = config.optimal_threads;
      const double cpu0 = common::process_cpu_ms();
      SolverBenchmarkResult::OptimalRun run;
      try {
        const Solution s = optimal.solve(c, o);
        ++r.verified;
        ++r.optimal_solved;
        run.length = static_cast<int>(s.turns.size());
        run.ms = s.elapsed_ms;
        run.nodes = s.nodes;
        ls.push_back(static_cast<double>(s.turns.size()));
        ts.push_back(s.elapsed_ms);
        nodes.push_back(static_cast<double>(s.nodes));
      } catch (const SolveError&) {
        ++r.optimal_timed_out;
      }
      run.cpu_ms = common::process_cpu_ms() - cpu0;
      if (run.length >= 0) cpus.push_back(run.cpu_ms);
      r.optimal_runs.push_back(run);
      // Progress on stderr: a random state can take minutes.
      fmt::print(stderr, "optimal state {}/{}: length {}, {:.0f} ms, CPU {:.0f} ms, {} nodes\n",
                 r.optimal_runs.size(), hard.size(), run.length, run.ms, run.cpu_ms, run.nodes);
    }
    r.optimal_mean_length = mean(ls);
    r.optimal_mean_ms = mean(ts);
    r.optimal_mean_cpu_ms = mean(cpus);
    r.optimal_max_cpu_ms = cpus.empty() ? 0 : *std::max_element(cpus.begin(), cpus.end());
    r.optimal_max_ms = ts.empty() ? 0 : *std::max_element(ts.begin(), ts.end());
    r.optimal_mean_nodes = mean(nodes);
    const double cpu_total = std::accumulate(cpus.begin(), cpus.end(), 0.0);
    r.optimal_nodes_per_s =
        cpu_total > 0 ? std::accumulate(nodes.begin(), nodes.end(), 0.0) / cpu_total * 1e3 : 0;
  }
  return r;
}

nlohmann::json to_json(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& r) {
  nlohmann::json curve = nlohmann::json::array();
  for (const BudgetPoint& p : r.curve) {
    curve.push_back({{"budget_ms", p.budget_ms},
                     {"states", p.states},
                     {"unsolved", p.unsolved},
                     {"mean_length", p.mean_length},
                     {"mean_ms", p.mean_ms},
                     {"mean_cpu_ms", p.mean_cpu_ms},
                     {"max_overrun_ms", p.max_overrun_ms},
                     {"max_cpu_overrun_ms", p.max_cpu_overrun_ms}});
  }
  nlohmann::json j{
      {"states", config.states},
      {"seed", config.seed},
      {"budget_clock", config.cpu_budget ? "thread_cpu" : "wall"},
      {"long_budget_states", config.long_budget_states},
      {"load_average", r.load_average},
      {"tables",
       {{"bytes", r.table_bytes},
        {"build_ms", r.build_ms},
        {"build_cpu_ms", r.build_cpu_ms},
        {"load_ms", r.load_ms},
        {"load_cpu_ms", r.load_cpu_ms}}},
      {"first_solution",
       {{"max_length", config.first_max_length},
        {"median_ms", r.first_median_ms},
        {"p99_ms", r.first_p99_ms},
        {"mean_ms", r.first_mean_ms},
        {"cpu_median_ms", r.first_cpu_median_ms},
        {"cpu_p99_ms", r.first_cpu_p99_ms},
        {"mean_length", r.first_mean_length}}},
      {"curve", curve},
      {"verified", r.verified},
  };
  if (config.optimal_states > 0) {
    j["optimal"] = {{"states", config.optimal_states},
                    {"scramble_length", config.optimal_scramble_length},
                    {"time_limit_ms", config.optimal_time_limit_ms},
                    {"threads", config.optimal_threads},
                    {"solved", r.optimal_solved},
                    {"timed_out", r.optimal_timed_out},
                    {"mean_length", r.optimal_mean_length},
                    {"mean_ms", r.optimal_mean_ms},
                    {"max_ms", r.optimal_max_ms},
                    {"mean_cpu_ms", r.optimal_mean_cpu_ms},
                    {"max_cpu_ms", r.optimal_max_cpu_ms},
                    {"mean_nodes", r.optimal_mean_nodes},
                    {"nodes_per_cpu_s", r.optimal_nodes_per_s},
                    {"large_table", r.optimal_large_table},
                    {"table_bytes", r.optimal_table_bytes},
                    {"table_load_ms", r.optimal_table_load_ms},
                    {"table_build_ms", r.optimal_table_build_ms}};
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& run : r.optimal_runs) {
      runs.push_back(
          {{"length", run.length}, {"ms", run.ms}, {"cpu_ms", run.cpu_ms}, {"nodes", run.nodes}});
    }
    j["optimal"]["runs"] = runs;
  }
  return j;
}

std::string to_text(const SolverBenchmarkConfig& config, const SolverBenchmarkResult& r) {
  std::string s = fmt::format("solver benchmark: {} random states, seed {}, load average {}\n",
                              config.states, config.seed, r.load_average);
  s += fmt::format("tables: {:.1f} MB, build {:.0f} ms (CPU {:.0f}), load {:.0f} ms (CPU {:.0f})\n",
                   static_cast<double>(r.table_bytes) / 1e6, r.build_ms, r.build_cpu_ms, r.load_ms,
                   r.load_cpu_ms);
  s += fmt::format(
      "first solution <= {}: median {:.3f} ms, p99 {:.3f} ms, mean {:.3f} ms (thread CPU: median "
      "{:.3f} ms, p99 {:.3f} ms), mean length {:.3f}\n",
      config.first_max_length, r.first_median_ms, r.first_p99_ms, r.first_mean_ms,
      r.first_cpu_median_ms, r.first_cpu_p99_ms, r.first_mean_length);
  s += fmt::format("budgets in {} time\n", config.cpu_budget ? "thread CPU" : "wall-clock");
  s += "budget_ms  states  mean_length  mean_ms  mean_cpu_ms  max_overrun_ms  max_cpu_overrun_ms  "
       "unsolved\n";
  for (const BudgetPoint& p : r.curve) {
    s += fmt::format("{:9g}  {:6}  {:11.3f}  {:7.3f}  {:11.3f}  {:14.3f}  {:18.3f}  {:8}\n",
                     p.budget_ms, p.states, p.mean_length, p.mean_ms, p.mean_cpu_ms,
                     p.max_overrun_ms, p.max_cpu_overrun_ms, p.unsolved);
  }
  if (config.optimal_states > 0) {
    s += fmt::format(
        "optimal: {} solved, {} timed out (limit {:g} ms), mean length {:.3f}, mean {:.1f} ms, max "
        "{:.1f} ms (CPU of all threads: mean {:.1f} ms, max {:.1f} ms)\n",
        r.optimal_solved, r.optimal_timed_out, config.optimal_time_limit_ms, r.optimal_mean_length,
        r.optimal_mean_ms, r.optimal_max_ms, r.optimal_mean_cpu_ms, r.optimal_max_cpu_ms);
    s += fmt::format(
        "optimal table: {} ({:.1f} MB, load {:.0f} ms, build {:.0f} ms); mean {:.3g} nodes, {:.3g} "
        "nodes per CPU second\n",
        r.optimal_large_table ? "large" : "phase-1 only",
        static_cast<double>(r.optimal_table_bytes) / 1e6, r.optimal_table_load_ms,
        r.optimal_table_build_ms, r.optimal_mean_nodes, r.optimal_nodes_per_s);
    s += "  length        ms    cpu_ms        nodes\n";
    for (const auto& run : r.optimal_runs) {
      s += fmt::format("  {:6}  {:8.1f}  {:8.1f}  {:11}\n", run.length, run.ms, run.cpu_ms,
                       run.nodes);
    }
  }
  s += fmt::format("verified solutions: {}\n", r.verified);
  return s;
}

}  // namespace bimanip::cube
