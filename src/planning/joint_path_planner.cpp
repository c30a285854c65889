#include "bimanip/planning/joint_path_planner.hpp"

#include <fmt/format.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>

namespace bimanip::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using effector::JointVector;
using effector::kArmDof;

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double path_length(const Path& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

JointVector to_joints(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  JointVector q;
  for (int j = 0; j < kArmDof; ++j) q[j] = v->values[j];
  return q;
}

std::string collision_text(const sim::Collision& c) {
  return fmt::format("{} / {} ({:.1f} mm)", c.a, c.b, 1000 * c.distance_m);
}

std::optional<std::string> outside_limits(const robot::ArmModel& am, const JointVector& q) {
  for (int j = 0; j < kArmDof; ++j)
    if (q[j] < am.joints[j].lower_rad || q[j] > am.joints[j].upper_rad)
      return fmt::format("{} at {:.1f} deg is outside its limits [{:.1f}, {:.1f}] deg",
                         am.joints[j].name, q[j] * 180 / M_PI, am.joints[j].lower_rad * 180 / M_PI,
                         am.joints[j].upper_rad * 180 / M_PI);
  return std::nullopt;
}

}  // namespace

std::optional<PathCollision> first_collision(sim::PlanningScene& scene, effector::Arm arm,
                                             const Path& path, double step_m, double step_rad) {
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector& a = path[s];
    const JointVector& b = path[s + 1];
    // Steps from the largest joint turn and from the farthest-moving point, measured on a coarse
    // subdivision (a point's path is longer than its chord: measured per piece).
    const int coarse = 32;
    double travel = 0;
    std::vector<Eigen::Vector3d> prev = scene.moving_points(arm, a);
    for (int k = 1; k <= coarse; ++k) {
      const std::vector<Eigen::Vector3d> now =
          scene.moving_points(arm, a + (b - a) * (static_cast<double>(k) / coarse));
      double piece = 0;
      for (std::size_t i = 0; i < now.size(); ++i)
        piece = std::max(piece, (now[i] - prev[i]).norm());
      travel += piece;
      prev = now;
    }
    // A point's path within a coarse piece (at most 1/32 of the segment) exceeds its chord by a
    // few percent: 1.2 covers it.
    const int n = std::max({1, static_cast<int>(std::ceil(1.2 * travel / step_m)),
                            static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step_rad))});
    for (int k = s == 0 ? 0 : 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      if (auto c = scene.collision(arm, a + (b - a) * f)) return PathCollision{s, f, *c};
    }
  }
  return std::nullopt;
}

JointPathPlanner::JointPathPlanner(sim::PlanningScene& scene, PlannerOptions options)
    : scene_(&scene), options_(options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

bool JointPathPlanner::coarse_line_free(effector::Arm arm, const JointVector& a,
                                        const JointVector& b) {
  const int n = std::max(
      1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / options_.planning_step_rad)));
  for (int k = 1; k < n; ++k)
    if (!scene_->collision_free(arm, a + (b - a) * (static_cast<double>(k) / n),
                                options_.planning_extra_padding_m))
      return false;
  return true;
}

PathResult JointPathPlanner::plan(const PathRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const long long checks0 = scene_->checks();
  PathResult out;
  const auto done = [&](PathResult& res) -> PathResult {
    res.planning_ms = elapsed_ms(t0);
    res.checks = scene_->checks() - checks0;
    res.length_rad = path_length(res.path);
    return res;
  };
  const robot::ArmModel& am = scene_->model().arms[index(r.arm)];
  for (const auto& [what, q] : {std::pair{"start", &r.start}, std::pair{"goal", &r.goal}}) {
    if (auto bad = outside_limits(am, *q)) {
      out.failure = fmt::format("{}: {}", what, *bad);
      return done(out);
    }
    if (auto c = scene_->collision(r.arm, *q)) {
      out.failure = fmt::format("{} in collision: {}", what, collision_text(*c));
      return done(out);
    }
  }
  const Path line{r.start, r.goal};
  if (coarse_line_free(r.arm, r.start, r.goal) &&
      !first_collision(*scene_, r.arm, line, options_.check_step_m, options_.check_step_rad)) {
    out.success = out.direct = true;
    out.path = line;
    return done(out);
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(kArmDof);
  ob::RealVectorBounds bounds(kArmDof);
  for (int j = 0; j < kArmDof; ++j) {
    bounds.setLow(j, am.joints[j].lower_rad);
    bounds.setHigh(j, am.joints[j].upper_rad);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  // Near the start and the goal the scene's padding is enough: they were checked with it, and
  // a start close to the cube (a pre-grasp) must not be refused by the planner's extra margin.
  const double near_ends = 10 * options_.planning_step_rad;
  ss.setStateValidityChecker([this, &r, near_ends](const ob::State* s) {
    const JointVector q = to_joints(s);
    const bool near = (q - r.start).norm() < near_ends || (q - r.goal).norm() < near_ends;
    return scene_->collision_free(r.arm, q, near ? 0.0 : options_.planning_extra_padding_m);
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(options_.planning_step_rad /
                                                               space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  for (int j = 0; j < kArmDof; ++j) {
    start[static_cast<unsigned>(j)] = r.start[j];
    goal[static_cast<unsigned>(j)] = r.goal[j];
  }
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  // A path the dense check refuses (it ran within a few mm of the padding where the planner's
  // coarser checks did not look) is planned again, a fresh tree each time, while budget is left.
  const auto budget_spent = [&] { return scene_->checks() - checks0 >= r.max_checks; };
  const ob::PlannerTerminationCondition ptc(
      [&] { return budget_spent() || elapsed_ms(t0) >= 1000.0 * r.timeout_s; });
  for (int attempt = 1;; ++attempt) {
    // OMPL looks at the condition between iterations only: none once it holds.
    const ob::PlannerStatus status =
        ptc() ? ob::PlannerStatus(ob::PlannerStatus::TIMEOUT) : ss.solve(ptc);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      const std::string budget = budget_spent() ? fmt::format("{} collision checks", r.max_checks)
                                                : fmt::format("{:.2f} s", r.timeout_s);
      out.failure =
          out.failure.empty()
              ? fmt::format("no collision-free path found in {} ({})", budget, status.asString())
              : out.failure + fmt::format("; no other path in {}", budget);
      return done(out);
    }
    // Without a time limit (OMPL's simplifyMax): a time-limited simplification would give another
    // path on a slower machine, and a seed must reproduce a run.
    ss.simplifySolution();
    out.path.clear();
    for (const ob::State* st : ss.getSolutionPath().getStates()) out.path.push_back(to_joints(st));
    out.path.front() = r.start;  // exactly the checked ends
    out.path.back() = r.goal;
    const auto c =
        first_collision(*scene_, r.arm, out.path, options_.check_step_m, options_.check_step_rad);
    if (!c) {
      out.success = true;
      out.failure.clear();
      return done(out);
    }
    out.failure = fmt::format("the planned path failed the dense check on segment {} at {:.3f}: {}",
                              c->segment, c->fraction, collision_text(c->collision));
    out.path.clear();
    ss.clear();  // a fresh tree
    if (attempt >= 3) return done(out);
  }
}

void seed_planner_rng(unsigned long seed) { ompl::RNG::setSeed(seed); }

}  // namespace bimanip::planning
