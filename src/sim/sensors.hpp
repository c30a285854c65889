#pragma once
// The cell's sensors read from MuJoCo (private to sim/): the wrist F/T sensor and the jaws'
// tactile pads, with the configured noise and bias.
//
// Wrist convention: the reading is the wrench the tool side (gripper and all it touches) exerts
// on the sensor, expressed in F_s, torque about the sensor origin. At rest it is the gripper's
// weight m*g (pointing down in the world); after gravity compensation it is the external
// wrench on the tool.

#include <mujoco/mujoco.h>

#include <array>
#include <random>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {

struct ArmSensorIds {
  int force_adr = -1;  // sensordata address of the force sensor
  int torque_adr = -1;
  std::array<std::array<int, 2>, 2> pad_geoms{};  // per jaw, its two groove faces
};

ArmSensorIds find_arm_sensors(const mjModel* m, effector::Arm arm);

// Noise-free wrist wrench in the sensor frame.
effector::Wrench wrist_wrench(const mjData* d, const ArmSensorIds& ids);

// Per jaw: contact flag and the summed normal force of its groove faces' contacts.
void read_tactile(const mjModel* m, const mjData* d, const ArmSensorIds& ids,
                  effector::GripperState& out);

class ForceTorqueNoise {
 public:
  ForceTorqueNoise(const ForceTorqueFault& fault, std::uint64_t seed) : fault_(fault), rng_(seed) {}
  void apply(effector::Wrench& w);

 private:
  ForceTorqueFault fault_;
  std::mt19937_64 rng_;
};

}  // namespace bimanip::sim
