#pragma once
// The planner on the real cell, ready to use: reads config/task.yaml (motion times, workspace
// positions), builds robot/'s cell kinematics from config/cell.yaml, the oracle on them and the
// planning cell. Owns all of them (they refer to each other), so it is neither copied nor moved.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/cell_kinematics.hpp"
#include "bimanip/task/cell_grasp_oracle.hpp"
#include "bimanip/task/execution_time.hpp"
#include "bimanip/task/planning_cell.hpp"

namespace bimanip::task {

// A measured pose of the cube at home (e.g. the localized one) as the planner takes it: the
// nearest of the 24 orientations indexes the plan; the position and the rotation about the world
// z axis left over place the home site. Roll and pitch left over are dropped: the cube rests on
// its post, so they are measurement error.
struct SnappedStart {
  int orientation = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;       // about world z, applied after orientation_matrix(orientation)
  double residual_rad = 0.0;  // the whole angle from orientation_matrix(orientation) to the pose
  // Rz(yaw) * orientation_matrix(orientation) at `position`: where the planner has the cube.
  [[nodiscard]] Eigen::Isometry3d T_world_cube() const;
};
SnappedStart snap_start_pose(const Eigen::Isometry3d& T_world_cube);

struct PlannerConfig {
  MotionTimes times;
  ExecutionTimes execution;  // the executed plan's estimate (execution_time.hpp)
  std::vector<CubeSite> cube_sites{CubeSite{}};  // positions relative to the cell's cube home
  int start_orientation = -1;
  // The cube's pose before the first grasp as measured (the localized one). When set, the home
  // site (cube_sites[0]) stands at its position turned by its yaw and start_orientation is its
  // nearest orientation (snap_start_pose): the first grasps are planned on it, and every
  // placement at home puts the cube back there, on its post. Unset: the cell's cube home,
  // axis-aligned, in start_orientation.
  std::optional<Eigen::Isometry3d> start_T_world_cube;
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
