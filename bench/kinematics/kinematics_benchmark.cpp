#include "kinematics_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <vector>

#include "bimanip/common/clock.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/grasp_feasibility.hpp"
#include "kdl_chain.hpp"

namespace bimanip::bench {
namespace {

using robot::JointVector;
using Clock = std::chrono::steady_clock;

constexpr double kSuccessTolerance = 1e-6;  // m and rad

struct Case {
  JointVector q_true;
  JointVector guess;
  Eigen::Isometry3d T_base_tool;
};

// CPU time of this thread: unlike wall time it does not count the time other processes hold
// the core, so the means stay comparable on a busy machine.
double thread_cpu_us() { return 1e3 * common::thread_cpu_ms(); }

// Runs `call` once per index: mean from the thread's CPU time over the batch, median and 99th
// percentile from per-call wall times (latency as a caller sees it, preemptions included).
void time_calls(std::size_t count, const std::function<void(std::size_t)>& call, SolverFigures& f) {
  std::vector<double> us(count);
  const double cpu0 = thread_cpu_us();
  for (std::size_t i = 0; i < count; ++i) {
    const auto t0 = Clock::now();
    call(i);
    us[i] = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  }
  const double cpu = thread_cpu_us() - cpu0;
  if (count == 0) return;
  f.mean_us = cpu / double(count);
  std::sort(us.begin(), us.end());
  f.p50_us = us[count / 2];
  f.p99_us = us[std::min(count - 1, std::size_t(0.99 * double(count)))];
}

// Times `solve` on every case, then scores its answers against the arm's FK and limits.
SolverFigures measure(const robot::ArmKinematics& arm, const std::vector<Case>& cases,
                      const std::function<std::optional<JointVector>(const Case&)>& solve) {
  SolverFigures f;
  std::vector<std::optional<JointVector>> answers(cases.size());
  time_calls(
      cases.size(), [&](std::size_t i) { answers[i] = solve(cases[i]); }, f);
  int success = 0, reached = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!answers[i]) continue;
    const robot::PoseError e =
        robot::pose_error(arm.T_base_tool(*answers[i]), cases[i].T_base_tool);
    if (e.position_m > kSuccessTolerance || e.rotation_rad > kSuccessTolerance) continue;
    ++reached;
    if (!arm.within_limits(*answers[i])) continue;
    ++success;
    f.max_error_m = std::max(f.max_error_m, e.position_m);
  }
  f.attempts = int(cases.size());
  f.success_rate = cases.empty() ? 0.0 : double(success) / double(cases.size());
  f.reached_rate = cases.empty() ? 0.0 : double(reached) / double(cases.size());
  return f;
}

std::vector<Case> make_cases(const robot::ArmKinematics& arm, const KinematicsBenchOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<Case> cases(std::size_t(std::max(0, o.poses)));
  for (Case& c : cases) {
    for (int i = 0; i < 6; ++i) {
      const robot::JointModel& j = arm.model().joints[std::size_t(i)];
      c.q_true[i] = std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng);
      const double noise =
          std::uniform_real_distribution<double>(-o.guess_noise_rad, o.guess_noise_rad)(rng);
      c.guess[i] = std::clamp(c.q_true[i] + noise, j.lower_rad, j.upper_rad);
    }
    c.T_base_tool = arm.T_base_tool(c.q_true);
  }
  return cases;
}

SolverFigures measure_feasibility(const robot::CellModel& model, const KinematicsBenchOptions& o) {
  const robot::CellKinematics cell(model);
  const robot::GraspFeasibility feasibility(cell);
  const robot::GraspGeometry geometry = robot::GraspGeometry(model);
  std::mt19937_64 rng(o.seed + 1);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  std::uniform_int_distribution<int> pick_orientation(0, 23), pick_face(0, 5), pick_pair(0, 31);
  std::uniform_int_distribution<int> pick_turn(1, 3);
  struct Check {
    Eigen::Isometry3d T_world_cube;
    robot::TurnGraspPair pair;
    int turns;
  };
  std::vector<Check> checks;
  for (int k = 0; k < o.feasibility_checks; ++k) {
    Eigen::Isometry3d T = model.T_world_cube_home;
    T.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    T.linear() = robot::cube_orientations()[std::size_t(pick_orientation(rng))];
    const auto pairs =
        robot::turn_grasp_pairs(robot::kAllFaces[std::size_t(pick_face(rng))], geometry);
    checks.push_back({T, pairs[std::size_t(pick_pair(rng))], pick_turn(rng)});
  }
  SolverFigures f;
  int feasible = 0;
  time_calls(
      checks.size(),
      [&](std::size_t i) {
        feasible += feasibility.check_turn(checks[i].T_world_cube, checks[i].pair, checks[i].turns)
                        .feasible();
      },
      f);
  f.attempts = int(checks.size());
  f.success_rate = f.reached_rate = checks.empty() ? 0.0 : double(feasible) / double(checks.size());
  return f;
}

nlohmann::json figures_json(const SolverFigures& f) {
  return {{"attempts", f.attempts},
          {"success_rate", f.success_rate},
          {"reached_rate", f.reached_rate},
          {"mean_us", f.mean_us},
          {"p50_us", f.p50_us},
          {"p99_us", f.p99_us},
          {"max_error_m", f.max_error_m}};
}

}  // namespace

KinematicsBenchResult run_kinematics_bench(const robot::CellModel& cell,
                                           const KinematicsBenchOptions& options) {
  KinematicsBenchResult r;
  r.options = options;
  const robot::ArmKinematics arm(cell.arms[0]);
  const std::vector<Case> cases = make_cases(arm, options);

  // Warm caches and the CPU clock before the first timed solver.
  for (std::size_t i = 0; i < std::min<std::size_t>(cases.size(), 500); ++i)
    (void)arm.inverse_numeric(cases[i].T_base_tool, cases[i].guess);
  r.closed_form = measure(
      arm, cases, [&](const Case& c) { return arm.inverse_nearest(c.T_base_tool, c.guess); });
  r.numeric = measure(arm, cases,
                      [&](const Case& c) { return arm.inverse_numeric(c.T_base_tool, c.guess); });

  const KDL::Chain chain = kdl_chain(cell.arms[0]);
  KDL::JntArray q_min(6), q_max(6);
  for (unsigned i = 0; i < 6; ++i) {
    q_min(i) = cell.arms[0].joints[i].lower_rad;
    q_max(i) = cell.arms[0].joints[i].upper_rad;
  }
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv ik_vel(chain);
  // KDL's defaults: 100 iterations, eps 1e-6 on the twist error.
  KDL::ChainIkSolverPos_NR_JL nr_jl(chain, q_min, q_max, fk, ik_vel);
  // LMA's default weights (rotation x 0.01) and eps (1e-5 on the squared error) stop with
  // rotation errors near 1e-3 rad; weigh position and rotation equally and ask for an error of
  // 1e-6 (E = |dx|^2 < 1e-12), the success criterion of every solver here.
  KDL::ChainIkSolverPos_LMA lma(chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-12);
  KDL::JntArray out(6);
  r.kdl_nr_jl = measure(arm, cases, [&](const Case& c) -> std::optional<JointVector> {
    if (nr_jl.CartToJnt(to_kdl(c.guess), to_kdl(c.T_base_tool), out) < 0) return std::nullopt;
    return from_kdl(out);
  });
  r.kdl_lma = measure(arm, cases, [&](const Case& c) -> std::optional<JointVector> {
    if (lma.CartToJnt(to_kdl(c.guess), to_kdl(c.T_base_tool), out) < 0) return std::nullopt;
    return from_kdl(out);
  });
  r.grasp_feasibility = measure_feasibility(cell, options);
  return r;
}

nlohmann::json to_json(const KinematicsBenchResult& r) {
  return {{"poses", r.options.poses},
          {"seed", r.options.seed},
          {"guess_noise_rad", r.options.guess_noise_rad},
          {"closed_form", figures_json(r.closed_form)},
          {"numeric", figures_json(r.numeric)},
          {"kdl_nr_jl", figures_json(r.kdl_nr_jl)},
          {"kdl_lma", figures_json(r.kdl_lma)},
          {"grasp_feasibility", figures_json(r.grasp_feasibility)}};
}

std::string to_text(const KinematicsBenchResult& r) {
  std::ostringstream s;
  s << "IK on " << r.options.poses << " random reachable poses (seed " << r.options.seed
    << ", guess within " << r.options.guess_noise_rad << " rad per joint)\n";
  const auto row = [&](const char* name, const SolverFigures& f) {
    s << "  " << name << ": success " << 100.0 * f.success_rate << "% (reached "
      << 100.0 * f.reached_rate << "%), mean " << f.mean_us << " us, p50 " << f.p50_us
      << " us, p99 " << f.p99_us << " us, max error " << f.max_error_m << " m\n";
  };
  row("closed_form", r.closed_form);
  row("numeric    ", r.numeric);
  row("kdl_nr_jl  ", r.kdl_nr_jl);
  row("kdl_lma    ", r.kdl_lma);
  s << "  speed-up closed_form vs kdl_nr_jl: "
    << (r.closed_form.mean_us > 0 ? r.kdl_nr_jl.mean_us / r.closed_form.mean_us : 0.0) << "x\n";
  s << "grasp feasibility (dual-arm face turn) on " << r.grasp_feasibility.attempts
    << " random checks: mean " << r.grasp_feasibility.mean_us << " us, p99 "
    << r.grasp_feasibility.p99_us << " us, " << 100.0 * r.grasp_feasibility.success_rate
    << "% feasible\n";
  return s.str();
}

}  // namespace bimanip::bench
