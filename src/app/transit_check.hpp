#pragma once
// The MP's transit check on the simulated cell's planning scene (agents::TransitChecker), for
// carries, Reach routes and Release way-outs. Each is checked as the arm will follow it, the
// blended trajectory through the plan's via-points (control::JointPathTrajectory), against the
// other arm where it stands (its jaws as measured) and the cube: attached to the carrier
// (attach_cube), in the other arm's hand, or standing, and the cell's obstacle boxes. A transit
// that meets them is planned around them by RRT-Connect in the whole scene (for a carry to the
// point above the placement, whose descent stays as planned); the new path is checked the same way
// before it is sent. One with no way around goes as planned if it only comes within the padding
// (its contact guard still stands), the finding in the phase's name; one that would hit is blocked.

#include "bimanip/agents/plan_execution.hpp"
#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/planning/joint_path_planner.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/planning_scene.hpp"

namespace bimanip::app {

class TransitCheck {
 public:
  // `boxes`: the cell's fixed obstacles (sim::SimConfig::obstacles), part of the scene.
  // `table`: the table under the workspace, a support like the post (sim::SimConfig::table).
  explicit TransitCheck(const robot::CellModel& model, std::vector<sim::ObstacleBox> boxes = {},
                        std::optional<sim::ObstacleBox> table = std::nullopt);
  agents::TransitPath operator()(const agents::TransitQuery& query);
  // RRT-Connect's time over the run's reroutes (computing, not robot time: the sim stands still).
  [[nodiscard]] double planning_ms() const { return planning_ms_; }

 private:
  void set_scene(const agents::TransitQuery& q, bool cube_meets_post);
  // The first collision along the blended trajectory from `start` through `via`: the arms' pairs
  // (the cube's included), and with `whole_scene` the table and the post too, up to a carry's
  // descent (which brings the carrier's jaws and the cube down to the post).
  struct Finding {
    std::string text;
    bool penetrates = false;  // not only within the padding: the arm would hit it
  };
  std::optional<Finding> meets(const agents::TransitQuery& q,
                               const std::vector<effector::JointVector>& via, bool whole_scene);
  std::optional<std::vector<effector::JointVector>> around(const agents::TransitQuery& q);
  // Two arms moving at once (TransitQuery::other_via): what they would come too near, if anything.
  std::optional<std::string> together(const agents::TransitQuery& q);
  // `placing`: its last segment exact, as a carry onto a support runs it.
  [[nodiscard]] control::JointPathTrajectory trajectory(
      effector::Arm arm, const effector::JointVector& start,
      const std::vector<effector::JointVector>& via, bool placing) const;

  robot::CellModel model_;
  sim::PlanningScene scene_;
  planning::JointPathPlanner planner_;
  double planning_ms_ = 0;
};

}  // namespace bimanip::app
