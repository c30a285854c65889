#pragma once
// One planning request end to end, shared by `bimanip plan` and `bimanip bench plan`: from a cube
// (solved here, with alternatives for co-optimization) or a given move sequence to the chosen
// plan and its skills, timed.

#include <optional>
#include <string>
#include <vector>

#include "bimanip/cube/two_phase_solver.hpp"
#include "bimanip/task/co_optimizer.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::task {

struct PlanRequest {
  std::optional<cube::CubieCube> cube;  // solve this ...
  std::vector<cube::FaceTurn> moves;    // ... or plan these turns
  std::string strategy = "optimal";     // "optimal" or "fixed"
  int alternatives = 8;                 // solver solutions compared (optimal strategy)
  int max_extra_moves = 2;              // how much longer than the shortest they may be
  double solver_time_ms = 30.0;         // the solver's budget for the alternatives...
  long long solver_max_nodes = 0;       // ...and in search nodes (0: none; SolveOptions')
  // The optimal strategy keeps the candidate this times fastest (default: the search's model).
  PlanTime executed_time;
};

struct PlanResult {
  ManipulationPlan plan;
  std::vector<SkillStep> steps;
  int candidates = 1;  // solutions planned
  int chosen = 0;      // which one won (0: the solver's shortest)
  std::vector<cube::FaceTurn> shortest;
  double shortest_time_s = 0.0;  // robot time of the shortest solution's optimal plan...
  double chosen_time_s = 0.0;    // ...and of the chosen one's (as the choice timed them)
  double solver_ms = 0.0;
  double planning_ms = 0.0;      // wall clock, solver included
  double planning_cpu_ms = 0.0;  // the planning thread's CPU time, solver included
};

// Throws std::invalid_argument for an unknown strategy or an empty request.
PlanResult make_plan(const PlannerSetup& setup, cube::TwoPhaseSolver& solver,
                     const PlanRequest& request);

}  // namespace bimanip::task
