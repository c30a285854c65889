#pragma once
// The paper's closed-chain claim on the simulated cell: the R face turned by the skill library's
// face turn (holder f2, turner f1) with a base calibration error of arm 2, under pure position
// control and under position-force control; internal wrist forces while both hands hold.
// Used by `bimanip bench closed-chain`.

#include <string>
#include <string_view>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/sim_config.hpp"
#include "bimanip/skill/library/face_turn.hpp"

namespace bimanip::app {

struct ClosedChainRun {
  bool completed = false;      // the skills succeeded and the cube's state advanced by R
  skill::library::WrenchStats closed;  // while both hands hold (grasp and turn phases)
  int jams = 0;                // jammed turn starts the cube saw
  // The whole cell (both arms, cube, sensors, controllers, skills; no rendering): simulated
  // time of the task against this thread's CPU time for it.
  double sim_s = 0.0, cpu_s = 0.0;
  skill::library::FaceTurnResult result;
};

// The rotation axes of arm2's base frame (x towards arm1, z up).
enum class BaseAxis { Roll, Pitch, Yaw };
std::string_view to_string(BaseAxis axis);
// Throws std::invalid_argument naming the accepted names.
BaseAxis parse_base_axis(const std::string& name);
// What an angle error about the axis does to the two-hand grasp (arm2's base is 1.05 m from the
// cube horizontally and 1.2 m below it), and whether it loads the closed chain.
std::string_view chain_effect(BaseAxis axis);

// arm2's base calibration error: a shift along its base x (the turner's approach; negative is
// away from the cube) and a rotation about one base axis. The default, -2 mm and 0.5 deg of
// pitch, is the 2 mm / 0.5 deg in the direction that loads the closed chain: pitch puts
// the cube 9.2 mm low, across the jaws, which only the pads' friction can carry, and 10.5 mm
// deeper along the approach, of which the -2 mm takes back 2 (yaw's and roll's 9-10 mm offsets
// lie along the jaws' closing axis, which the force-limited jaws absorb by floating).
struct ChainError {
  double position_mm = -2.0;
  double angle_deg = 0.5;
  BaseAxis angle_axis = BaseAxis::Pitch;
};

// arm2's base moved by `error` on top of `config`.
ClosedChainRun run_closed_chain(const robot::CellModel& model, sim::SimConfig config,
                                const ChainError& error, skill::library::TurnControl control);

// Writes DIR/calibration_sweep.png and .csv (peak internal force of both controllers for base
// errors of 0..5 mm away from the cube, with 0.25 deg per mm about `angle_axis`) and
// DIR/turn_wrench.png and .csv (the turner's force and torque against time through approach, grasp,
// a jammed turn and release). Returns the files written.
std::vector<std::string> write_closed_chain_plots(const robot::CellModel& model,
                                                  const sim::SimConfig& config, BaseAxis angle_axis,
                                                  const std::string& dir);

}  // namespace bimanip::app
