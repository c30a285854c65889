#pragma once
// The planner on the real cell, ready to use: reads config/task.yaml (motion times, workspace
// positions), builds robot/'s cell kinematics from config/cell.yaml, the oracle on them and the
// planning cell. Owns all of them (they refer to each other), so it is neither copied nor moved.

#include <memory>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/cell_kinematics.hpp"
#include "bimanip/task/cell_grasp_oracle.hpp"
#include "bimanip/task/planning_cell.hpp"

namespace bimanip::task {

struct PlannerConfig {
  MotionTimes times;
  std::vector<CubeSite> cube_sites{CubeSite{}};  // positions relative to the cell's cube home
  int start_orientation = -1;
  // The executor's approach/retract distance along the tool z; the planner keeps only grasps
  // whose pre-grasp pose is reachable (CellLayout::pre_grasp_offset_m).
  double pre_grasp_offset_m = 0.06;
};

// Parses the `planner:` section; std::invalid_argument naming the key ("planner.times.slide_s:
// must be positive, got -1") on bad input. `source` names the text in messages.
PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& source);
PlannerConfig load_planner_config(const std::string& path);
// $BIMANIP_PLANNER_CONFIG, else config/task.yaml of the source tree, else the installed copy.
std::string default_planner_config_path();

class PlannerSetup {
 public:
  // Throws std::invalid_argument when the cell cannot hold the cube at all (jaw width).
  PlannerSetup(robot::CellModel cell, const PlannerConfig& config);
  // From files (the defaults when empty).
  static std::unique_ptr<PlannerSetup> load(const std::string& cell_path = {},
                                            const std::string& planner_path = {});
  PlannerSetup(const PlannerSetup&) = delete;
  PlannerSetup& operator=(const PlannerSetup&) = delete;

  [[nodiscard]] const robot::CellKinematics& kinematics() const { return *kinematics_; }
  [[nodiscard]] const CellGraspOracle& oracle() const { return *oracle_; }
  [[nodiscard]] const PlanningCell& cell() const { return *cell_; }
  [[nodiscard]] Eigen::Isometry3d start_T_world_cube() const {
    return cell_->T_world_cube(cell_->start_placement());
  }

 private:
  std::unique_ptr<robot::CellKinematics> kinematics_;
  std::unique_ptr<CellGraspOracle> oracle_;
  std::unique_ptr<PlanningCell> cell_;
};

}  // namespace bimanip::task
