#include "app/carry_check.hpp"

#include <fmt/format.h>

#include <array>

#include "bimanip/control/joint_path_trajectory.hpp"

namespace bimanip::app {

namespace {
constexpr int kPlanTries = 3;           // RRT-Connect draws anew each try
constexpr double kSampleStepS = 0.005;  // along the trajectory; the dense check fills in between
}  // namespace

CarryCheck::CarryCheck(const robot::CellModel& model)
    : model_(model), scene_(model_), planner_(scene_) {}

std::optional<std::string> CarryCheck::meets(effector::Arm arm, const effector::JointVector& start,
                                             const std::vector<effector::JointVector>& via,
                                             bool world_before_descent) {
  std::vector<effector::JointVector> points{start};
  points.insert(points.end(), via.begin(), via.end());
  // The blends' shape depends on the via-points alone; the limits only time it.
  const control::JointLimits l =
      control::scaled_joint_limits(model_.arms[static_cast<std::size_t>(index(arm))], 1.0);
  const control::JointPathTrajectory traj(points, l.velocity, l.acceleration);
  const int descent = static_cast<int>(points.size()) - 1;  // heading for the placement
  // Up to the descent (the whole scene if asked), then the rest: the other arm only, for the
  // placement brings the carrier's jaws and the cube down to the post.
  std::array<planning::Path, 2> parts;
  std::array<double, 2> t0{0, 0};
  for (double t = 0; t < traj.duration(); t += kSampleStepS) {
    const std::size_t k = traj.heading_for(t) < descent ? 0 : 1;
    if (k == 1 && parts[1].empty()) {
      t0[1] = t;
      if (!parts[0].empty()) parts[1].push_back(parts[0].back());
    }
    parts[k].push_back(traj.sample(t).position);
  }
  parts[1].push_back(traj.goal());
  const planning::PlannerOptions checks;
  for (std::size_t k = 0; k < 2; ++k) {
    if (parts[k].empty()) continue;
    scene_.set_arms_only(k == 1 || !world_before_descent);
    const auto hit = planning::first_collision(scene_, arm, parts[k], checks.check_step_m,
                                               checks.check_step_rad);
    scene_.set_arms_only(false);
    if (!hit) continue;
    const double t = t0[k] + kSampleStepS * (static_cast<double>(hit->segment) + hit->fraction);
    return fmt::format("{} / {} {:.2f} s into it, heading for via-point {}", hit->collision.a,
                       hit->collision.b, t, traj.heading_for(t));
  }
  return std::nullopt;
}

// To the point above the placement in the whole scene (the table, the post, the other arm), then
// the plan's descent; the path as it will be followed checked again. A carry that starts from the
// post (its start too near it) is planned with the post allowed.
std::optional<std::vector<effector::JointVector>> CarryCheck::around(const agents::CarryQuery& q) {
  const effector::JointVector above = q.via.size() >= 2 ? q.via[q.via.size() - 2] : q.via.back();
  scene_.attach_cube(q.carrier, q.T_tool_cube, true);
  if (!scene_.collision_free(q.carrier, q.start))
    scene_.attach_cube(q.carrier, q.T_tool_cube, false);
  for (int k = 0; k < kPlanTries; ++k) {
    const planning::PathResult r = planner_.plan({q.carrier, q.start, above, 1.0});
    planning_ms_ += r.planning_ms;
    if (!r.success) return std::nullopt;
    std::vector<effector::JointVector> via(r.path.begin() + 1, r.path.end());
    via.push_back(q.via.back());
    if (!meets(q.carrier, q.start, via, true)) return via;
  }
  return std::nullopt;
}

agents::CarryPath CarryCheck::operator()(const agents::CarryQuery& q) {
  if (q.via.empty()) return {q.via, ""};
  scene_.set_joint_positions(effector::other(q.carrier), q.other);
  scene_.set_jaw_width(q.carrier, q.carrier_jaw_width_m);
  scene_.set_jaw_width(effector::other(q.carrier), q.other_jaw_width_m);
  scene_.attach_cube(q.carrier, q.T_tool_cube);
  agents::CarryPath out{q.via, ""};
  if (const auto hit = meets(q.carrier, q.start, q.via, false)) {
    const std::string found = "the planned carry meets " + *hit;
    if (const auto via = around(q))
      out = {*via, found + fmt::format("; rerouted around it ({} via-points)", via->size()), true};
    else
      out.detail = found + "; no way around it found: as planned";
  }
  scene_.detach_cube();
  return out;
}

}  // namespace bimanip::app
