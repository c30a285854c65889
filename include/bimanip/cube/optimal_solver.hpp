#pragma once
// Optimal solver (fewest moves, half-turn metric): IDA* with an admissible heuristic made of
// the tables the two-phase solver already has: the exact phase-1 distance seen along each of the
// three axes (the distance to each axis' subgroup bounds the distance to solved) and the exact
// distance of the corners alone (corner-permutation class x twist, 6 MB).

#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::cube {

class OptimalSolver {
 public:
  OptimalSolver();
  explicit OptimalSolver(const SolverTables& tables);

  // A shortest solution (optimal_proven = true), or SolveError if the time limit ends the
  // search first or no solution has at most options.max_length moves.
  Solution solve(const CubieCube& cube, const SolveOptions& options);

  // The heuristic's value at `cube` (a lower bound on its distance to solved).
  [[nodiscard]] int lower_bound(const CubieCube& cube) const;

 private:
  const SolverTables& t_;
};

}  // namespace bimanip::cube
