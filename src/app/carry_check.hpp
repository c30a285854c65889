#pragma once
// The MP's carry check on the simulated cell's planning scene (agents::CarryChecker). Each carry is
// checked as the arm will follow it, the blended trajectory through the plan's via-points
// (control::JointPathTrajectory) sampled densely, against the other arm where it stands and with
// the cube attached to the carrier (sim::PlanningScene::attach_cube). A carry that meets the other
// arm is planned around it by RRT-Connect to the point above the placement, whose descent stays as
// planned; the new path is checked the same way before it is sent. A carry with no way around goes
// as planned (its contact guard still stands), the finding in the phase's name.

#include "bimanip/agents/plan_execution.hpp"
#include "bimanip/planning/joint_path_planner.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/planning_scene.hpp"

namespace bimanip::app {

class CarryCheck {
 public:
  explicit CarryCheck(const robot::CellModel& model);
  agents::CarryPath operator()(const agents::CarryQuery& query);
  // RRT-Connect's time over the run's reroutes (computing, not robot time: the sim stands still).
  [[nodiscard]] double planning_ms() const { return planning_ms_; }

 private:
  // The first collision along the blended trajectory from `start` through `via`: the arms' pairs,
  // and with `world_before_descent` the whole scene until it heads down to the placement.
  std::optional<std::string> meets(effector::Arm arm, const effector::JointVector& start,
                                   const std::vector<effector::JointVector>& via,
                                   bool world_before_descent);
  std::optional<std::vector<effector::JointVector>> around(const agents::CarryQuery& q);

  robot::CellModel model_;
  sim::PlanningScene scene_;
  planning::JointPathPlanner planner_;
  double planning_ms_ = 0;
};

}  // namespace bimanip::app
