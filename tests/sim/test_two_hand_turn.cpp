// The closed-chain turn under pure position control: fine with exact bases, internal force
// builds up with a base calibration error (the paper's claim, measured in full by the
// control layer's closed-chain bench).
#include <gtest/gtest.h>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/two_hand_turn.hpp"

namespace bimanip::sim {
namespace {

TEST(TwoHandTurn, ExactBasesTurnRWithLittleInternalForce) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  SimCell cell(model, SimConfig{});
  const TwoHandGrasp grasp = plan_r_turn_grasp(model, model.T_world_cube_home);
  const PositionTurnResult r = position_controlled_turn(cell, grasp);
  EXPECT_TRUE(r.completed);
  // The jaws close by a full-force step command: the grooves' impact on the edges peaks at ~34 N
  // for a few steps, so the grasp is judged by its RMS (5.0 N measured).
  EXPECT_LT(r.grasp.rms_force_n, 8.0);
  EXPECT_LT(r.turn.peak_force_n, 10.0);
}

TEST(TwoHandTurn, ACalibrationErrorBuildsInternalForce) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  SimConfig config;
  config.faults.base_error.position_m = Eigen::Vector3d(0.002, 0, 0);
  config.faults.base_error.rpy_rad = Eigen::Vector3d(0, 0, 0.5 * M_PI / 180);
  SimCell cell(model, config);
  const PositionTurnResult r =
      position_controlled_turn(cell, plan_r_turn_grasp(model, model.T_world_cube_home));
  // 38.5 N measured (exact bases: 5.9 N in the turn).
  EXPECT_GT(std::max(r.grasp.peak_force_n, r.turn.peak_force_n), 25.0);
}

}  // namespace
}  // namespace bimanip::sim
