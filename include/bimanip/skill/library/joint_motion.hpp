#pragma once
// Basic skills a manipulation plan is executed with, one automaton each: a joint-space motion of
// one arm to a plan's q_target, and the jaws closing on (or letting go of) the cube. The plan
// (task::SkillStep) gives joint goals, so these move in joint space; a face turn is a joint-6
// motion of the turner while the holder's jaws stay closed.

#include <memory>
#include <string>

#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::skill::library {

// Moves `arm` to `goal` (synchronized trapezoidal profiles); fails when it takes longer than
// `timeout_s`, or, when `max_force_n` > 0, when the wrist force exceeds it (unexpected contact).
std::shared_ptr<skill::Automaton> joint_motion(CellIo& io, Arm arm,
                                               const effector::JointVector& goal, double timeout_s,
                                               double max_force_n = 0.0,
                                               const std::string& name = "move");

// Closes the jaws with `grip_force_n` as the force limit; succeeds when both pads touch with at
// least `min_pad_force_n` each (what the driver's jaw servo gives near the closed width can be
// well under the limit), fails ("no_object") when the jaws close on nothing.
std::shared_ptr<skill::Automaton> close_jaws(CellIo& io, Arm arm, double grip_force_n,
                                             double min_pad_force_n, double timeout_s = 2.0);

// Opens the jaws to `width_m`; fails ("still_attached") when a pad still touches at the timeout.
std::shared_ptr<skill::Automaton> open_jaws(CellIo& io, Arm arm, double width_m,
                                            double timeout_s = 2.0);

}  // namespace bimanip::skill::library
