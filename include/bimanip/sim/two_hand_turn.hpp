#pragma once
// The closed-chain face turn under pure joint position control, as a baseline: arm 1 holds the
// cube's L and middle layers (f2), arm 2 the R layer (f1), both across a face diagonal, and arm 2's
// gripper roll (joint 6) follows a quarter-turn ramp while nothing yields. Grasp poses come from
// the robot IK on the *model's* bases, so a base calibration error in the sim becomes internal
// force in the closed chain (the paper's argument for position-force control). Used by `bimanip
// sim-turn` and the bench.

#include <array>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::sim {

struct TwoHandGrasp {
  robot::JointVector q_holder;  // arm1: f2 from L (approach along the cube's +x)
  robot::JointVector q_turner;  // arm2: f1 on R (approach along the cube's -x)
  int turn_direction =
      1;  // +1: joint 6 turns up (a clockwise R), -1: down (R'), whichever has room
};

// Throws std::runtime_error with the IK's reason when an arm cannot reach its grasp.
TwoHandGrasp plan_r_turn_grasp(const robot::CellModel& model,
                               const Eigen::Isometry3d& T_world_cube);

struct TurnPhaseStats {
  double peak_force_n = 0.0;    // largest |F - F_rest| at either wrist
  double rms_force_n = 0.0;     // RMS of |F - F_rest| over both wrists and all steps
  double peak_torque_nm = 0.0;  // largest |T - T_rest|
  std::array<double, 2> peak_force_per_arm_n{0.0, 0.0};
};

struct PositionTurnResult {
  bool completed = false;  // the cube's state advanced by exactly that quarter turn of R
  TurnPhaseStats grasp;    // while both grippers close
  TurnPhaseStats turn;     // while joint 6 turns and holds
  int turn_steps = 0;
  int contacts = 0, constraint_rows = 0;  // MuJoCo's counts mid-turn
  double turn_cpu_s = 0.0;  // this thread's CPU time for the turn phase (throughput figures)
};

// Runs grasp, turn and release on `cell` (whose cube must be at T_world_cube, all layers aligned).
PositionTurnResult position_controlled_turn(SimCell& cell, const TwoHandGrasp& grasp,
                                            double turn_time_s = 1.0);

}  // namespace bimanip::sim
