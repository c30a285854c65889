#pragma once
// The kinematics benchmark behind `bimanip bench kinematics` and bench/bench_kinematics: the
// closed-form and numerical IK of robot/ against Orocos KDL's NR_JL and LMA solvers on the same
// random reachable poses and the same chain, plus the dual-arm grasp feasibility check.
// KDL lives only here, never in bimanip::robot.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::bench {

struct SolverFigures {
  int attempts = 0;
  double success_rate = 0.0;  // solution within the limits reproducing the pose (1e-6 m, rad)
  double reached_rate = 0.0;  // pose reproduced, whatever the limits (LMA ignores them)
  double mean_us = 0.0;       // thread CPU time per call (robust to other processes)
  double p50_us = 0.0;        // per-call wall time, median
  double p99_us = 0.0;        // per-call wall time, 99th percentile
  double max_error_m = 0.0;   // worst position error over the successes
};

struct KinematicsBenchOptions {
  int poses = 10000;
  std::uint64_t seed = 1;
  double guess_noise_rad = 0.1;  // the "nearby guess": each joint off by up to this much
  int feasibility_checks = 2000;
};

struct KinematicsBenchResult {
  KinematicsBenchOptions options;
  SolverFigures closed_form, numeric, kdl_nr_jl, kdl_lma;
  SolverFigures grasp_feasibility;  // check_turn() of random pairs near the handling pose
};

[[nodiscard]] KinematicsBenchResult run_kinematics_bench(const robot::CellModel& cell,
                                                         const KinematicsBenchOptions& options);
[[nodiscard]] nlohmann::json to_json(const KinematicsBenchResult& result);
[[nodiscard]] std::string to_text(const KinematicsBenchResult& result);

}  // namespace bimanip::bench
