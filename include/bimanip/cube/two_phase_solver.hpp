#pragma once
// Kociemba's two-phase solver: phase 1 takes the cube into the subgroup <U,D,R2,L2,F2,B2>
// (twist, flip and UD-slice solved), phase 2 solves it inside the subgroup. It searches from
// the three axes and on the inverse (six searches interleaved by phase-1 length on one thread)
// and keeps searching for shorter solutions until the length target or the time budget is met.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {

struct SolverTables;

// How optimal mode gets its large table (optimal_table.hpp): use the cache file if there is
// one, build (minutes) and cache it if missing, or never use it (the small heuristic only).
enum class OptimalTableUse : std::uint8_t { IfCached, Build, Off };

// The clock a solve's time budget runs on: wall-clock time (steady clock), or the CPU time of
// the searching thread (for measurements on a shared machine).
enum class BudgetClock { Wall, ThreadCpu };

struct SolveOptions {
  int max_length = 21;        // no solution longer than this (half-turn metric)
  double time_limit_ms = 10;  // wall-clock budget of the whole call
  int target_length = 0;      // stop as soon as a solution this short is found (0: keep going)
  bool optimal = false;       // fewest moves (OptimalSolver); time_limit_ms still bounds it
  OptimalTableUse optimal_table = OptimalTableUse::Off;  // the command uses IfCached
  // Optimal mode's search threads; the solution is the same whatever the count. With the
  // thread-CPU clock, each thread has the whole budget.
  int threads = 1;
  // What time_limit_ms counts: wall-clock time, or the solving thread's CPU time (for
  // benchmarks on a shared machine: what the wall budget would buy on an idle core).
  BudgetClock budget_clock = BudgetClock::Wall;
  // The two-phase search's budget in nodes besides the time (0: none): with it, and a time limit
  // it never reaches, a cube gets the same solution on a loaded machine as on an idle one.
  long long max_nodes = 0;
};

struct Solution {
  std::vector<FaceTurn> turns;
  double elapsed_ms = 0;
  bool optimal_proven = false;     // the search space was exhausted: no shorter solution exists
  bool stopped_on_budget = false;  // the time budget ended the search
  long long nodes = 0;             // search nodes visited (phase 1 + phase 2)
};

// No solution within max_length in the time budget (or an invalid request).
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TwoPhaseSolver {
 public:
  TwoPhaseSolver();  // on the process-wide tables (loaded or built on first use)
  explicit TwoPhaseSolver(const SolverTables& tables);
  ~TwoPhaseSolver();
  TwoPhaseSolver(const TwoPhaseSolver&) = delete;
  TwoPhaseSolver& operator=(const TwoPhaseSolver&) = delete;

  // A verified solution; throws SolveError if none within the limits.
  Solution solve(const CubieCube& cube, const SolveOptions& options = {});

  // Up to `count` distinct verified solutions at most `max_extra_moves` longer than the
  // shortest found, shortest first (ties in the order found), within the time budget (and
  // `max_nodes` search nodes, if positive: SolveOptions::max_nodes).
  std::vector<Solution> alternatives(const CubieCube& cube, int count, int max_extra_moves,
                                     double time_limit_ms, int max_length = 21,
                                     long long max_nodes = 0);

 private:
  class Search;
  const SolverTables& tables_;
  std::unique_ptr<Search> search_;
};

// Applies `turns` to `cube` and tells whether that solves it.
bool solves(const CubieCube& cube, const std::vector<FaceTurn>& turns);

}  // namespace bimanip::cube
