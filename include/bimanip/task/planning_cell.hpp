#pragma once
// The cell as the planner sees it: the cube's possible placements, every arm state (grasp x
// placement x joint solution within limits, from the oracle's inverse kinematics, computed once)
// and, per face, every configuration in which one arm holds that face's layer (f1) and the other
// the two remaining layers from the opposite side (f2) -- eq. (3)-(4) of the paper.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/task/grasp_state.hpp"
#include "bimanip/task/motion_time_model.hpp"

namespace bimanip::task {

// A pose of the shared workspace where the holder may put the cube. The cube's 24 orientations
// there are `rotation * orientation_matrix(o)`: a site whose rotation puts a body diagonal of the
// cube along the line between the arms lets both arms reach all three axes (docs/architecture.md,
// task/: why two sites).
struct CubeSite {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  bool turns = true;  // face turns may happen here (else only hand-overs)
  // The cube rests on a support here (the post at home): only the f1 arm may turn, since the f2
  // side's turn (or a split turn) turns the whole cube and would drag it over the support.
  bool supported = false;
};

struct CellLayout {
  robot::GraspGeometry geometry;  // the cell's cube and jaws: where the grasp frames are
  // Where the holder may put the cube in the shared workspace ([0] = home, axis-aligned: the
  // cube's start pose).
  std::vector<CubeSite> cube_sites{CubeSite{}};
  // The cube's orientation at home before the first grasp; -1: any (the identification phase
  // that precedes the turns leaves the cube in whichever orientation the plan wants).
  int start_orientation = -1;
  PerArm<JointVector> home_q{JointVector::Zero(), JointVector::Zero()};
  // The executor approaches every grasp from, and retracts to, the tool pose this far back along
  // its z axis (the pre-grasp pose); a state counts only if that pose is reachable on the same
  // inverse-kinematics branch. 0: not checked.
  double pre_grasp_offset_m = 0.0;
};

class TurnGraph;

class PlanningCell {
 public:
  PlanningCell(const GraspOracle& oracle, MotionTimeModel motion, CellLayout layout);
  PlanningCell(const PlanningCell&) = delete;  // its graph refers to it (return it by value only)
  PlanningCell& operator=(const PlanningCell&) = delete;
  ~PlanningCell();

  // The planner's precomputed search graph on this cell (built on first use, not thread-safe).
  [[nodiscard]] const TurnGraph& graph() const;

  [[nodiscard]] const GraspOracle& oracle() const { return *oracle_; }
  [[nodiscard]] const MotionTimeModel& motion() const { return motion_; }
  [[nodiscard]] const CellLayout& layout() const { return layout_; }

  [[nodiscard]] int placements() const { return static_cast<int>(layout_.cube_sites.size()) * 24; }
  // Whether the cube rests on a support at `placement` (only f1 turns there).
  [[nodiscard]] bool supported(int placement) const;
  // Whether the first grasps may take the cube at `placement`.
  [[nodiscard]] bool is_start(int placement) const {
    return layout_.start_orientation < 0 ? placement < 24 : placement == layout_.start_orientation;
  }
  // The start placement (the first one allowed).
  [[nodiscard]] int start_placement() const { return std::max(0, layout_.start_orientation); }
  [[nodiscard]] Eigen::Isometry3d T_world_cube(int placement) const;
  [[nodiscard]] Eigen::Isometry3d T_world_tool(int placement, const GraspId& g) const;

  [[nodiscard]] const ArmState& state(int id) const {
    return states_.at(static_cast<std::size_t>(id));
  }
  [[nodiscard]] int state_count() const { return static_cast<int>(states_.size()); }
  // Ids of the arm states of `arm` holding `g` at `placement` (one per joint solution).
  [[nodiscard]] const std::vector<int>& states(Arm arm, int placement, const GraspId& g) const;
  // The id of the state with joint vector q (within 1e-3 rad), or -1.
  [[nodiscard]] int find_state(Arm arm, int placement, const GraspId& g,
                               const JointVector& q) const;

  // Configurations ready to turn `face` (f1 on it, f2 on the opposite side), all placements.
  [[nodiscard]] const std::vector<CellConfig>& turn_ready(cube::Face face) const;
  // Why no configuration can turn `face` (the inverse-kinematics reasons), if none can.
  [[nodiscard]] std::string why_not_turnable(cube::Face face) const;

  // Rest-to-rest joint motion time between two states of one arm (tabulated for speed).
  [[nodiscard]] double motion_s(int from, int to) const;
  // jaws_conflict of two states' grasps (tabulated).
  [[nodiscard]] bool conflict(int a, int b) const {
    return conflict_[pair_index(grasp_index(state(a).grasp), grasp_index(state(b).grasp))];
  }

  // Placements where arm `holder` can hold grasp gh while the other arm holds go: where a
  // hand-over may stop to change the grasp across axes.
  [[nodiscard]] const std::vector<int>& stations(Arm holder, const GraspId& gh,
                                                 const GraspId& go) const {
    return stations_[holder][pair_index(grasp_index(gh), grasp_index(go))];
  }

  // Whether both arms may hold the cube in these states at once: the jaws grip different
  // cubies and the arms' bodies keep clear (oracle.arms_clear, cached: not thread-safe).
  [[nodiscard]] bool compatible(int a, int b) const;

  // Where the wrist of state `id` ends after turning its tool by signed_quarters * 90 degrees
  // about the tool's z axis, following the turn within the limits (cached: not thread-safe).
  [[nodiscard]] const std::optional<JointVector>& wrist_turn_end(int id, int signed_quarters) const;

 private:
  // The index of a pair of grasps in the kGrasps x kGrasps tables, widened before multiplying.
  [[nodiscard]] static std::size_t pair_index(int a, int b) {
    return static_cast<std::size_t>(a) * kGrasps + static_cast<std::size_t>(b);
  }
  [[nodiscard]] std::size_t slot(Arm arm, int placement, const GraspId& g) const;

  const GraspOracle* oracle_;
  MotionTimeModel motion_;
  CellLayout layout_;
  std::array<Eigen::Isometry3d, kGrasps> tool_frames_;
  std::vector<ArmState> states_;
  std::vector<std::vector<int>> by_slot_;  // (arm, placement, grasp) -> state ids
  std::vector<std::string> slot_failure_;  // the oracle's reason when a slot is empty
  std::array<std::vector<CellConfig>, 6> turn_ready_;
  PerArm<int> arm_begin_{};  // states of arm a: [arm_begin_[a], arm_end_[a])
  PerArm<int> arm_end_{};
  std::vector<float> motion_table_;  // per arm, row-major, when small enough
  PerArm<std::size_t> motion_offset_{};
  std::vector<bool> conflict_;
  PerArm<std::vector<std::vector<int>>> stations_;  // [holder][gh * kGrasps + go]
  mutable std::vector<std::int8_t> clear_cache_;    // arm1 state x arm2 state: 0 unknown, 1, -1
  mutable std::vector<std::optional<JointVector>> turn_end_;  // (state, +1 -1 +2 -2)
  mutable std::vector<bool> turn_known_;
  mutable std::unique_ptr<TurnGraph> graph_;
};

}  // namespace bimanip::task
