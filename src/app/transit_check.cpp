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
// How late or early either of two arms moving together may run against the other (their skills
// start on the same servo step and follow the same trajectory generator; the lag of position
// control is a few servo steps).
constexpr double kTogetherSlackS = 0.1;

struct Samples {
  planning::Path q;
  std::vector<double> t;
};

bool quick_clear(sim::PlanningScene& scene, effector::Arm arm, const planning::Path& samples) {
  for (const effector::JointVector& q : samples)
    if (!scene.collision_free(arm, q, kQuickExtraM)) return false;
  return true;
}

// The trajectory's scan points, each kept where the next would be farther than the bound from the
// last one kept, split where it heads for via-point `descent` (a carry's descent; none: all in the
// first part).
std::array<Samples, 2> sampled(const control::JointPathTrajectory& traj,
                               const effector::JointVector& start, int descent) {
  std::array<Samples, 2> parts;  // before the descent, the descent
  effector::JointVector last = start;
  const auto add = [&](std::size_t k, double t, const effector::JointVector& x) {
    parts[k].q.push_back(x);
    parts[k].t.push_back(t);
    last = x;
  };
  double t_prev = 0;
  effector::JointVector prev = start;
  std::size_t k_prev = 0;
  add(0, 0, start);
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
  return parts;
}
}  // namespace

TransitCheck::TransitCheck(const robot::CellModel& model, std::vector<sim::ObstacleBox> boxes,
                           std::optional<sim::ObstacleBox> table)
    : model_(model),
      scene_(model_, {.boxes = std::move(boxes), .table = std::move(table)}),
      planner_(scene_) {}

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

// The blended trajectory the arm will follow from `start` through `via`, at the arm's limits.
control::JointPathTrajectory TransitCheck::trajectory(effector::Arm arm,
                                                      const effector::JointVector& start,
                                                      const std::vector<effector::JointVector>& via,
                                                      bool placing) const {
  // The blends' shape depends on the via-points alone; the limits only time it. A placing carry
  // comes straight down onto its support (Move's `place`).
  return control::joint_path_from(
      start, via,
      control::scaled_joint_limits(model_.arms[static_cast<std::size_t>(index(arm))], 1.0),
      {.exact_last_segment = placing});
}

std::optional<TransitCheck::Finding> TransitCheck::meets(
    const agents::TransitQuery& q, const std::vector<effector::JointVector>& via,
    bool whole_scene) {
  const bool placing = q.cube == Cube::Carried && q.placing;
  const control::JointPathTrajectory traj = trajectory(q.arm, q.start, via, placing);
  // A placing carry's descent: heading for its last point, the placement.
  const int descent = placing ? static_cast<int>(via.size()) : static_cast<int>(via.size()) + 1;
  const std::array<Samples, 2> parts = sampled(traj, q.start, descent);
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

// To the goal (for a placing carry the point above the placement, then its descent) in the whole
// scene; the path as it will be followed checked again. A carry that starts from the post (its
// start too near it) is planned with the post allowed.
std::optional<std::vector<effector::JointVector>> TransitCheck::around(
    const agents::TransitQuery& q) {
  const bool carry = q.cube == Cube::Carried;
  const bool placing = carry && q.placing;
  const effector::JointVector goal =
      placing && q.via.size() >= 2 ? q.via[q.via.size() - 2] : q.via.back();
  if (carry) {
    set_scene(q, true);
    if (!scene_.collision_free(q.arm, q.start)) set_scene(q, false);
  }
  for (int k = 0; k < kPlanTries; ++k) {
    const planning::PathResult r = planner_.plan({q.arm, q.start, goal});
    planning_ms_ += r.planning_ms;
    if (!r.success) return std::nullopt;
    std::vector<effector::JointVector> via(r.path.begin() + 1, r.path.end());
    if (placing) via.push_back(q.via.back());
    if (!meets(q, via, true)) return via;
  }
  return std::nullopt;
}

// Both arms moving from now: each of the mover's samples against every sample of the other's
// within kTogetherSlackS of it in time (and the one before that window: the other is between the
// two), so that either arm running that much late or early keeps clear. The other arm stands at
// its path's end once there, and so does the mover. Both samplings' gaps are covered: each sample
// twice the quick pass's distance clear beyond the padding. The arms and the cube only, as the
// plan's paths are checked.
std::optional<std::string> TransitCheck::together(const agents::TransitQuery& q) {
  const effector::Arm other = effector::other(q.arm);
  const control::JointPathTrajectory mine = trajectory(q.arm, q.start, q.via, false);
  const control::JointPathTrajectory theirs = trajectory(other, q.other, q.other_via, q.placing);
  const Samples a = sampled(mine, q.start, static_cast<int>(q.via.size()) + 1)[0];
  const Samples b = sampled(theirs, q.other, static_cast<int>(q.other_via.size()) + 1)[0];
  scene_.set_arms_only(true);
  std::optional<std::string> found;
  std::size_t first = 0;  // b's first sample that may fall in the window
  for (std::size_t i = 0; i < a.q.size() && !found; ++i) {
    const double lo = a.t[i] - kTogetherSlackS;
    const double hi = i + 1 == a.q.size() ? theirs.duration() : a.t[i] + kTogetherSlackS;
    while (first + 1 < b.q.size() && b.t[first + 1] < lo) ++first;
    for (std::size_t j = first; j < b.q.size() && b.t[j] <= hi; ++j) {
      scene_.set_joint_positions(other, b.q[j]);
      const auto c = scene_.collision(q.arm, a.q[i], 2 * kQuickExtraM);
      if (!c) continue;
      found = fmt::format("{} / {}, {} {:.2f} s into its path, {} {:.2f} s into the carry", c->a,
                          c->b, effector::name(q.arm), a.t[i], effector::name(other), b.t[j]);
      break;
    }
  }
  scene_.set_arms_only(false);
  scene_.set_joint_positions(other, q.other);
  return found;
}

agents::TransitPath TransitCheck::operator()(const agents::TransitQuery& q) {
  if (q.via.empty()) return {q.via, ""};
  set_scene(q, false);
  if (!q.other_via.empty()) {
    const std::optional<std::string> near = together(q);
    scene_.detach_cube();
    return {q.via, near ? "too near the carry: " + *near : "", false, near.has_value()};
  }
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
