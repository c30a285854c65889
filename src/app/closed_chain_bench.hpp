#pragma once
// The paper's closed-chain claim on the simulated cell: the R face turned by the skill library's
// face turn (holder f2, turner f1) with a base calibration error of arm 2, under pure position
// control and under position-force control; internal wrist forces while both hands hold.
// Used by `bimanip bench closed-chain`.

#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/sim_config.hpp"
#include "bimanip/skill/library/face_turn.hpp"

namespace bimanip::app {

struct ClosedChainRun {
  bool completed = false;      // the skills succeeded and the cube's state advanced by R
  skills::WrenchStats closed;  // while both hands hold (grasp and turn phases)
  int jams = 0;                // jammed turn starts the cube saw
  // The whole cell (both arms, cube, sensors, controllers, skills; no rendering): simulated
  // time of the task against this thread's CPU time for it.
  double sim_s = 0.0, cpu_s = 0.0;
  skills::FaceTurnResult result;
};

// arm2's base moved by error_mm along x and error_deg in yaw on top of `config`.
ClosedChainRun run_closed_chain(const robot::CellModel& model, sim::SimConfig config,
                                double error_mm, double error_deg, skills::TurnControl control);

// Writes DIR/calibration_sweep.png and .csv (peak internal force of both controllers for base
// errors 0..5 mm, with 0.25 deg of yaw per mm) and DIR/turn_wrench.png and .csv (the turner's
// force and torque against time through approach, grasp, a jammed turn and release).
// Returns the files written.
std::vector<std::string> write_closed_chain_plots(const robot::CellModel& model,
                                                  const sim::SimConfig& config,
                                                  const std::string& dir);

}  // namespace bimanip::app
