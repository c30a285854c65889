#pragma once
// The planner's benchmark, shared by `bimanip bench plan` and bench/bench_plan.cpp: on random
// cube states, plan with co-optimization and with the fixed rule, re-check every plan
// independently (plan_verifier: forward kinematics of every grasp, the cube solved), and report
// feasibility, robot time against the fixed rule, the co-optimization gain and planning time.

#include <cstdint>
#include <nlohmann/json.hpp>

#include "bimanip/task/manipulation_plan.hpp"
#include "bimanip/task/planner_setup.hpp"

namespace bimanip::task {

struct PlanBenchOptions {
  int states = 100;
  std::uint64_t seed = 1;
  int alternatives = 8;
};

nlohmann::json run_plan_benchmark(const PlannerSetup& setup, const PlanBenchOptions& options);

// The cube's pose when the plan's first grasp takes it.
Eigen::Isometry3d plan_start_pose(const PlanningCell& cell, const ManipulationPlan& plan);

}  // namespace bimanip::task
