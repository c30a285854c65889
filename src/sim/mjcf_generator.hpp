#pragma once
// MJCF (MuJoCo's XML) of the whole cell, generated from the robot model so that the kinematics
// (robot/) and the simulation share one set of parameters: two arms on their (real, possibly
// mis-calibrated) bases, parallel-jaw grippers whose jaws are tactile V-grooves (flat pads when
// the gripper's groove_face is 0) and a wrist F/T sensor, the Rubik's cube with six layer
// rotors, a pedestal, and the global and eye-in-hand cameras.

#include <string>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {

// Throws std::invalid_argument naming the arm/joint when the model cannot be simulated
// (wrong joint count, zero axis, mass not positive, inverted limits).
std::string generate_mjcf(const robot::CellModel& model, const SimConfig& config);

// The base pose the simulation really uses: the model's one with the configured calibration error.
Eigen::Isometry3d real_base_pose(const robot::CellModel& model, const SimConfig& config,
                                 effector::Arm arm);

}  // namespace bimanip::sim
