#pragma once
// Collision-free joint paths for one arm (MoveIt's "planning request" in a cell's planning scene):
// the straight joint line when it is free (checked coarsely first, then densely), else OMPL's
// RRT-Connect (the paper's reference [17])
// in the arm's joint box, its path shortcut-simplified, and every returned path re-checked by
// `first_collision` at 1 mm / 0.5 degree steps. The other arm is an obstacle where the scene has
// it. Paths are via-points; the arm's trajectory generator times them at its limits.
//
// OMPL draws from its process-wide generator: call `seed_planner_rng` once, before the first
// plan, for runs that repeat.

#include <optional>
#include <string>
#include <vector>

#include "bimanip/sim/planning_scene.hpp"

namespace bimanip::planning {

using Path = std::vector<effector::JointVector>;

struct PathRequest {
  effector::Arm arm = effector::Arm::A1;
  effector::JointVector start = effector::JointVector::Zero();
  effector::JointVector goal = effector::JointVector::Zero();
  // The request's budget in collision checks (the line's, RRT-Connect's, the re-checks'): a seed
  // gives the same path, or the same failure, on a loaded machine as on an idle one. 15 times the
  // most of 300 random pairs (`bimanip bench reach --pairs 300`: 13212); about 1 s on an idle core.
  long long max_checks = 200000;
  // A wall-clock cap besides, for a machine far slower than this one.
  double timeout_s = 10.0;
};

struct PathResult {
  bool success = false;
  std::string failure;  // "start in collision: arm1_link3 / table", "no collision-free path ..."
  Path path;            // start, via-points, goal
  bool direct = false;  // the straight joint line was free
  double planning_ms = 0;
  double length_rad = 0;  // sum of the segments' joint-space lengths
  long long checks = 0;   // collision checks made
};

struct PlannerOptions {
  // Collision checks along a motion while planning (joint-space distance): up to 12 mm apart at
  // the jaws of a stretched arm, so a surface between two checks comes at most ~6 mm nearer...
  double planning_step_rad = 0.01;
  // ...than this margin that planning keeps beyond the scene's padding (not near the start and
  // the goal, which need only the scene's padding). Measured: 0.005 rad with 5 mm plans 200 of
  // 200 pairs at median 16 ms, p99 220 ms; this at 13 ms, 139 ms (`bimanip bench reach`).
  double planning_extra_padding_m = 0.008;
  double check_step_m = 0.001;               // the final re-check: no point moves farther...
  double check_step_rad = 0.5 * M_PI / 180;  // ...and no joint turns more, between checks
};

// Where the dense check first finds a collision on a path.
struct PathCollision {
  std::size_t segment = 0;  // from path[segment] to path[segment + 1]
  double fraction = 0;      // along it
  sim::Collision collision;
};

// Checks the path at steps that move no point of the arm (link origins, the jaw centre and the
// gripper's corners) farther than `step_m` and no joint more than `step_rad`: independent of the
// planner's own (coarser) motion checks.
std::optional<PathCollision> first_collision(sim::PlanningScene& scene, effector::Arm arm,
                                             const Path& path, double step_m, double step_rad);

class JointPathPlanner {
 public:
  explicit JointPathPlanner(sim::PlanningScene& scene, PlannerOptions options = {});
  PathResult plan(const PathRequest& request);

 private:
  // The straight line at the planning step and padding (the quick refusal before the dense one).
  bool coarse_line_free(effector::Arm arm, const effector::JointVector& a,
                        const effector::JointVector& b);
  sim::PlanningScene* scene_;
  PlannerOptions options_;
};

void seed_planner_rng(unsigned long seed);

}  // namespace bimanip::planning
