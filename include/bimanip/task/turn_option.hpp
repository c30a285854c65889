#pragma once
// The ways to make one face turn from a configuration ready for it: the f1 arm turns the layer,
// or the f2 arm turns the rest of the cube (which turns the cube as a whole in the world), and a
// half turn may go either way -- or be split: both wrists turn a quarter at once in opposite
// senses (the layer turns relative to the rest by the sum), in the time of one quarter turn. The
// turning wrist must stay inside its joint range all the way (followed in small steps with the
// oracle), which is what keeps the winding in check.

#include <optional>
#include <vector>

#include "bimanip/task/planning_cell.hpp"

namespace bimanip::task {

struct TurnOption {
  Arm turner = Arm::A1;     // the arm whose wrist turns
  int signed_quarters = 1;  // right-handed quarter turns of the turner's tool about its z axis
  JointVector q_from = JointVector::Zero();
  JointVector q_to = JointVector::Zero();
  CellConfig after;
  double cost_s = 0.0;
  // A split turn: the other arm (the f2 side; the turner is then the f1 arm) turns its tool by
  // partner_quarters at the same time; the face turns by signed_quarters + partner_quarters.
  int partner_quarters = 0;  // 0: the other arm holds still
  JointVector partner_from = JointVector::Zero();
  JointVector partner_to = JointVector::Zero();
  [[nodiscard]] bool split() const { return partner_quarters != 0; }
};

// The arm holding the f1 grasp in a turn-ready configuration.
Arm f1_arm(const PlanningCell& cell, const CellConfig& c);

// Follows the tool of `arm` from q_start while it rotates by `angle_rad` about its own z axis;
// the final joint vector, or nothing if a step leaves the limits or jumps between solutions.
std::optional<JointVector> follow_wrist_turn(const GraspOracle& oracle, Arm arm,
                                             const JointVector& q_start, double angle_rad);

// Every feasible way to make `turn` from `before` (appended to `out`, cleared first).
void enumerate_turns(const PlanningCell& cell, const CellConfig& before, cube::FaceTurn turn,
                     std::vector<TurnOption>& out);

}  // namespace bimanip::task
