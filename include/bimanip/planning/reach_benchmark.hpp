#pragma once
// `bimanip bench reach`: seeded random start/goal pairs of arm1 in the cell (tool poses around the
// cube that IK reaches without collision, arm2 at its viewing pose as an obstacle), each planned
// by JointPathPlanner and every returned path re-checked densely in a second planning scene, at
// steps from a Lipschitz bound (not the planner's own check).

#include <cstdint>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::planning {

struct ReachBenchmarkOptions {
  int pairs = 1000;
  std::uint64_t seed = 1;
  long long max_checks = 200000;  // per request (PathRequest's)
  double timeout_s = 10.0;
};

struct ReachBenchmarkResult {
  int pairs = 0, solved = 0, direct = 0;
  // Returned paths the independent re-check found within the padding less its 1 mm step.
  int dense_check_collisions = 0;
  double median_ms = 0, p99_ms = 0, max_ms = 0;      // planning time, all requests
  double planned_median_ms = 0, planned_p99_ms = 0;  // of the requests RRT-Connect planned
  double mean_length_rad = 0, mean_via_points = 0;   // of the solved paths
  double mean_checks = 0;                            // collision checks per request
  long long max_checks = 0;                          // the most one request made
  int poses_sampled = 0;                             // tool poses tried to find the configs
  std::vector<std::string> failures;                 // the first few, by pair
};

ReachBenchmarkResult run_reach_benchmark(const robot::CellModel& model,
                                         const ReachBenchmarkOptions& options);

}  // namespace bimanip::planning
