#pragma once
// The planner's discrete world: where the cube is (a position of the shared workspace and one of
// its 24 orientations), each arm's grasp with the joint solution it uses (which fixes the wrist
// winding), and the configurations in which both arms hold the cube.

#include <vector>

#include "bimanip/task/grasp.hpp"
#include "bimanip/task/grasp_oracle.hpp"

namespace bimanip::task {

// Cube placement: index = position * 24 + orientation.
struct Placement {
  int position = 0;
  int orientation = 0;
  [[nodiscard]] int index() const { return position * 24 + orientation; }
  static Placement from_index(int i) { return {i / 24, i % 24}; }
  bool operator==(const Placement&) const = default;
};

// One arm holding the cube with `grasp` at `placement`, in joint configuration `q`.
struct ArmState {
  Arm arm = Arm::A1;
  int placement = 0;
  GraspId grasp;
  JointVector q = JointVector::Zero();
};

// Both arms hold the cube: state ids into the PlanningCell's table, one per arm.
struct CellConfig {
  int placement = 0;
  PerArm<int> state{-1, -1};
  bool operator==(const CellConfig&) const = default;
};

}  // namespace bimanip::task
