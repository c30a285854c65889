// The controller's eye-in-hand camera pose (CellIo::capture): from the measured joints and the
// cell model, the same as the simulator's on the nominal cell, and off by the base's calibration
// error when one is injected (the controller does not know it; the simulator's pose would).
#include <gtest/gtest.h>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::sim {
namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

struct Poses {
  Eigen::Isometry3d controller, simulator;
};

Poses eye_poses(const SimConfig& config) {
  SimCell cell(model(), config);
  skill::library::CellIo io(cell, model());
  effector::CameraInfo from_model, from_sim;
  (void)io.capture("arm1_eye", &from_model);
  (void)cell.capture("arm1_eye", &from_sim);
  EXPECT_TRUE(from_model.intrinsics.fx == from_sim.intrinsics.fx);
  return {from_model.T_world_camera, from_sim.T_world_camera};
}

TEST(CellIoCamera, TheEyeCameraPoseComesFromTheModelAndTheJoints) {
  const Poses nominal = eye_poses({});
  EXPECT_LT((nominal.controller.translation() - nominal.simulator.translation()).norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(nominal.controller.linear().transpose() * nominal.simulator.linear())
                .angle(),
            1e-6);
  SimConfig off;
  off.faults.base_error.arm = effector::Arm::A1;
  off.faults.base_error.position_m = Eigen::Vector3d(0.002, 0, 0);
  const Poses shifted = eye_poses(off);
  EXPECT_LT((shifted.controller.translation() - nominal.controller.translation()).norm(), 1e-6);
  EXPECT_NEAR((shifted.simulator.translation() - nominal.simulator.translation()).norm(), 0.002,
              1e-6);
}

}  // namespace
}  // namespace bimanip::sim
