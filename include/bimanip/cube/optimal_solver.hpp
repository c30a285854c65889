#pragma once
// Optimal solver (fewest moves, half-turn metric): IDA* with an admissible heuristic, the
// maximum of the exact distance of the corners alone (corner-permutation class x twist, 6 MB)
// and a phase-1-based table seen along each of the three axes (the distance to each axis'
// target bounds the distance to solved). That table is the large one of optimal_table.hpp
// (phase 1 x the places of four corners, 4.93 GB) when it is available, else the two-phase
// solver's phase-1 table (35 MB): the same answers, the large table finds them far sooner.

#include <memory>

#include "bimanip/cube/two_phase_solver.hpp"

namespace bimanip::cube {

struct OptimalTable;
struct Refinement;

class OptimalSolver {
 public:
  OptimalSolver();
  // `large`: the table to use whatever the options say (else optimal_table(options)).
  explicit OptimalSolver(const SolverTables& tables, const OptimalTable* large = nullptr);
  ~OptimalSolver();
  OptimalSolver(const OptimalSolver&) = delete;
  OptimalSolver& operator=(const OptimalSolver&) = delete;

  // A shortest solution (optimal_proven = true), or SolveError if the time limit ends the
  // search first or no solution has at most options.max_length moves.
  Solution solve(const CubieCube& cube, const SolveOptions& options);

  // The heuristic's value at `cube` (a lower bound on its distance to solved).
  [[nodiscard]] int lower_bound(const CubieCube& cube,
                                OptimalTableUse use = OptimalTableUse::Off) const;

 private:
  const SolverTables& t_;
  const OptimalTable* large_;
  std::unique_ptr<Refinement> trivial_;  // the phase-1 table's (no extra coordinate)
};

}  // namespace bimanip::cube
