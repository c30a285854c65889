#include "bimanip/planning/reach_benchmark.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "bimanip/planning/joint_path_planner.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/camera_view.hpp"

namespace bimanip::planning {
namespace {

using effector::Arm;
using effector::JointVector;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, q * (v.size() - 1) + 0.5))];
}

// A collision-free arm1 configuration whose tool is somewhere around the cube, any orientation.
JointVector random_config(const robot::CellModel& model, sim::PlanningScene& scene,
                          std::mt19937_64& rng, int& sampled) {
  const robot::ArmModel& am = model.arms[0];
  const robot::ArmKinematics kin(am);
  const Eigen::Vector3d c = model.T_world_cube_home.translation();
  std::uniform_real_distribution<double> x(-0.35, 0.15), y(-0.25, 0.25), z(-0.15, 0.3), u(-1, 1);
  std::normal_distribution<double> n(0, 1);
  for (;;) {
    ++sampled;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = c + Eigen::Vector3d(x(rng), y(rng), z(rng));
    T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    JointVector ref;
    for (int j = 0; j < effector::kArmDof; ++j)
      ref[j] = 0.5 * (am.joints[j].lower_rad + am.joints[j].upper_rad) +
               0.5 * u(rng) * (am.joints[j].upper_rad - am.joints[j].lower_rad);
    const auto q = kin.inverse_nearest(model.T_world_base[0].inverse() * T, ref);
    if (q && scene.collision_free(Arm::A1, *q)) return *q;
  }
}

// The independent re-check: uniform steps along each segment, as many as a Lipschitz bound says
// keep every point of the arm within `step_m` of the last check (each joint's turn times its
// lever, the farthest the chain beyond it reaches) and every joint within `step_rad`. A path
// collides if it comes within the scene's padding less one step (the planner's own check holds
// the padding on its steps; between two checks a point may be a step nearer).
bool dense_recheck_collides(sim::PlanningScene& scene, const robot::ArmModel& am, const Path& path,
                            double step_m, double step_rad) {
  std::array<double, effector::kArmDof> lever{};
  double beyond = am.T_flange_tool.translation().norm() + am.gripper.max_width_m / 2 + 0.05;
  for (int j = effector::kArmDof - 1; j >= 0; --j) {
    lever[static_cast<std::size_t>(j)] = beyond;
    beyond += am.joints[j].T_parent_joint.translation().norm();
  }
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector d = path[s + 1] - path[s];
    double sweep = 0;
    for (int j = 0; j < effector::kArmDof; ++j)
      sweep += std::abs(d[j]) * lever[static_cast<std::size_t>(j)];
    const int n = std::max({1, static_cast<int>(std::ceil(sweep / step_m)),
                            static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step_rad))});
    for (int k = 0; k <= n; ++k)
      if (!scene.collision_free(Arm::A1, path[s] + d * (static_cast<double>(k) / n), -step_m))
        return true;
  }
  return false;
}

}  // namespace

ReachBenchmarkResult run_reach_benchmark(const robot::CellModel& model,
                                         const ReachBenchmarkOptions& o) {
  seed_planner_rng(o.seed);
  sim::PlanningScene scene(model), checker(model);
  if (const auto q2 = robot::default_cube_view_joints(model, Arm::A2)) {
    scene.set_joint_positions(Arm::A2, *q2);
    checker.set_joint_positions(Arm::A2, *q2);
  }
  JointPathPlanner planner(scene);
  std::mt19937_64 rng(o.seed);
  ReachBenchmarkResult r;
  std::vector<double> all_ms, planned_ms;
  double checks = 0;
  for (int i = 0; i < o.pairs; ++i) {
    const JointVector start = random_config(model, scene, rng, r.poses_sampled);
    const JointVector goal = random_config(model, scene, rng, r.poses_sampled);
    const PathResult p = planner.plan({Arm::A1, start, goal, o.max_checks, o.timeout_s});
    ++r.pairs;
    all_ms.push_back(p.planning_ms);
    checks += static_cast<double>(p.checks);
    r.max_checks = std::max(r.max_checks, p.checks);
    if (!p.success) {
      if (r.failures.size() < 10) r.failures.push_back(fmt::format("pair {}: {}", i, p.failure));
      continue;
    }
    ++r.solved;
    r.direct += p.direct ? 1 : 0;
    if (!p.direct) planned_ms.push_back(p.planning_ms);
    r.mean_length_rad += p.length_rad;
    r.mean_via_points += static_cast<double>(p.path.size()) - 2;
    if (dense_recheck_collides(checker, model.arms[0], p.path, 0.001, 0.5 * M_PI / 180))
      ++r.dense_check_collisions;
  }
  r.median_ms = quantile(all_ms, 0.5);
  r.p99_ms = quantile(all_ms, 0.99);
  r.max_ms = all_ms.empty() ? 0 : *std::max_element(all_ms.begin(), all_ms.end());
  r.planned_median_ms = quantile(planned_ms, 0.5);
  r.planned_p99_ms = quantile(planned_ms, 0.99);
  if (r.solved > 0) {
    r.mean_length_rad /= r.solved;
    r.mean_via_points /= r.solved;
  }
  r.mean_checks = r.pairs > 0 ? checks / r.pairs : 0;
  return r;
}

}  // namespace bimanip::planning
