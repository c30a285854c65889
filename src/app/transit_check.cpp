#include "app/transit_check.hpp"

#include <fmt/format.h>

#include <array>

#include "bimanip/control/joint_path_trajectory.hpp"

namespace bimanip::app {

using Cube = agents::TransitQuery::Cube;

namespace {
constexpr int kPlanTries = 3;  // RRT-Connect draws anew each try
// Samples along the trajectory (scanned every 0.5 ms) at most 0.01 rad of summed joint motion
// apart: no point of the arm, within 1.5 m of every joint axis, moves more than 15 mm between two.
// The quick pass needs each sample 8 mm clear beyond the padding (a point between two samples is
// within 7.5 mm of one); only a part that fails it gets the dense check (1 mm / 0.5 deg).
constexpr double kScanStepS = 0.0005;  // 5.5 mrad at the joints' summed top speeds
constexpr double kSampleL1Rad = 0.01;
constexpr double kQuickExtraM = 0.008;
constexpr double kHitM = 0.0001;  // closer than this is a hit, not a near miss

struct Samples {
  planning::Path q;
  std::vector<double> t;
};

bool quick_clear(sim::PlanningScene& scene, effector::Arm arm, const planning::Path& samples) {
  for (const effector::JointVector& q : samples)
    if (!scene.collision_free(arm, q, kQuickExtraM)) return false;
  return true;
}
}  // namespace

TransitCheck::TransitCheck(const robot::CellModel& model, std::vector<sim::ObstacleBox> boxes)
    : model_(model), scene_(model_, {.boxes = std::move(boxes)}), planner_(scene_) {}

// A held cube meets the post only when asked: a carry lifts it off the post and puts it back, and
// the other arm may hold it there.
void TransitCheck::set_scene(const agents::TransitQuery& q, bool cube_meets_post) {
  scene_.set_joint_positions(effector::other(q.arm), q.other);
  scene_.set_jaw_width(q.arm, q.jaw_width_m);
  scene_.set_jaw_width(effector::other(q.arm), q.other_jaw_width_m);
  switch (q.cube) {
    case Cube::Carried:
      scene_.attach_cube(q.arm, q.T_tool_cube, cube_meets_post);
      break;
    case Cube::HeldByOther:
      scene_.attach_cube(effector::other(q.arm), q.T_tool_cube, false);
      break;
    case Cube::Standing:
      scene_.detach_cube();
      scene_.set_cube_pose(q.T_world_cube);
      break;
  }
}

std::optional<TransitCheck::Finding> TransitCheck::meets(
    const agents::TransitQuery& q, const std::vector<effector::JointVector>& via,
    bool whole_scene) {
  std::vector<effector::JointVector> points{q.start};
  points.insert(points.end(), via.begin(), via.end());
  // The blends' shape depends on the via-points alone; the limits only time it.
  const control::JointLimits l =
      control::scaled_joint_limits(model_.arms[static_cast<std::size_t>(index(q.arm))], 1.0);
  const control::JointPathTrajectory traj(points, l.velocity, l.acceleration);
  // A carry's descent: heading for its last point, the placement.
  const int descent = q.cube == Cube::Carried ? static_cast<int>(points.size()) - 1
                                              : static_cast<int>(points.size());
  std::array<Samples, 2> parts;  // before the descent, the descent
  effector::JointVector last = q.start;
  const auto add = [&](std::size_t k, double t, const effector::JointVector& x) {
    parts[k].q.push_back(x);
    parts[k].t.push_back(t);
    last = x;
  };
  // Each scan point kept where the next would be farther than the bound from the last one kept.
  double t_prev = 0;
  effector::JointVector prev = q.start;
  std::size_t k_prev = 0;
  add(0, 0, q.start);
  for (double t = kScanStepS; t < traj.duration(); t += kScanStepS) {
    const std::size_t k = traj.heading_for(t) < descent ? 0 : 1;
    const effector::JointVector x = traj.sample(t).position;
    if (k == 1 && parts[1].q.empty()) {
      add(0, t_prev, prev);
      add(1, t_prev, prev);
    } else if ((x - last).lpNorm<1>() > kSampleL1Rad) {
      add(k_prev, t_prev, prev);
    }
    t_prev = t;
    prev = x;
    k_prev = k;
  }
  add(parts[1].q.empty() ? 0 : 1, traj.duration(), traj.goal());
  const planning::PlannerOptions checks;
  for (std::size_t k = 0; k < 2; ++k) {
    if (parts[k].q.empty()) continue;
    scene_.set_arms_only(k == 1 || !whole_scene);
    const bool quick = quick_clear(scene_, q.arm, parts[k].q);
    const auto hit = quick ? std::nullopt
                           : planning::first_collision(scene_, q.arm, parts[k].q,
                                                       checks.check_step_m, checks.check_step_rad);
    // Would it hit, not only come within the padding? Some sample penetrating says so.
    bool penetrates = hit && hit->collision.distance_m < 0;
    for (std::size_t i = 0; hit && i < parts[k].q.size() && !penetrates; ++i)
      penetrates = !scene_.collision_free(q.arm, parts[k].q[i], kHitM - scene_.padding_m());
    scene_.set_arms_only(false);
    if (!hit) continue;
    const std::vector<double>& ts = parts[k].t;
    const double t = ts[hit->segment] + hit->fraction * (ts[hit->segment + 1] - ts[hit->segment]);
    return Finding{fmt::format("{} / {} {:.2f} s into it, heading for via-point {}",
                               hit->collision.a, hit->collision.b, t, traj.heading_for(t)),
                   penetrates};
  }
  return std::nullopt;
}

// To the goal (for a carry the point above the placement, then its descent) in the whole scene;
// the path as it will be followed checked again. A carry that starts from the post (its start
// too near it) is planned with the post allowed.
std::optional<std::vector<effector::JointVector>> TransitCheck::around(
    const agents::TransitQuery& q) {
  const bool carry = q.cube == Cube::Carried;
  const effector::JointVector goal =
      carry && q.via.size() >= 2 ? q.via[q.via.size() - 2] : q.via.back();
  if (carry) {
    set_scene(q, true);
    if (!scene_.collision_free(q.arm, q.start)) set_scene(q, false);
  }
  for (int k = 0; k < kPlanTries; ++k) {
    const planning::PathResult r = planner_.plan({q.arm, q.start, goal, 1.0});
    planning_ms_ += r.planning_ms;
    if (!r.success) return std::nullopt;
    std::vector<effector::JointVector> via(r.path.begin() + 1, r.path.end());
    if (carry) via.push_back(q.via.back());
    if (!meets(q, via, true)) return via;
  }
  return std::nullopt;
}

agents::TransitPath TransitCheck::operator()(const agents::TransitQuery& q) {
  if (q.via.empty()) return {q.via, ""};
  set_scene(q, false);
  agents::TransitPath out{q.via, ""};
  if (const auto hit = meets(q, q.via, false)) {
    const std::string found = "the planned path meets " + hit->text;
    if (const auto via = around(q)) {
      out = {*via, found + fmt::format("; rerouted around it ({} via-points)", via->size()), true};
    } else if (hit->penetrates) {
      out.detail = "no collision-free path: " + found + ", and RRT-Connect found no way around it";
      out.blocked = true;
    } else {
      out.detail = found + " within the padding; no way around it found: as planned";
    }
  }
  scene_.detach_cube();
  return out;
}

}  // namespace bimanip::app
