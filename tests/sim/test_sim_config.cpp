#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {
namespace {

TEST(SimConfig, EmptyIsNominal) {
  const SimConfig c = parse_sim_config("");
  EXPECT_DOUBLE_EQ(c.servo_period_s, 0.002);
  EXPECT_DOUBLE_EQ(c.cube.jam_probability, 0.0);
  EXPECT_TRUE(c.faults.base_error.position_m.isZero());
}

TEST(SimConfig, ReadsFaults) {
  const SimConfig c = parse_sim_config(R"(
seed: 7
cube: {jam_probability: 0.25, breakaway_torque_nm: 0.8}
faults:
  base_error: {arm: arm1, position_m: [0.002, 0, 0], rpy_rad: [0, 0, 0.0087]}
  ft: {force_noise_n: 0.5, force_bias_n: [1, 2, 3]}
  camera: {noise_std: 4, light_scale: 0.5}
  gripper: {friction_scale: 0.3}
  hand_eye: {arm: arm2, position_m: [0, 0.001, 0], rpy_rad: [0.005, 0, 0]}
)");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.faults.hand_eye.arm, effector::Arm::A2);
  EXPECT_DOUBLE_EQ(c.faults.hand_eye.position_m.y(), 0.001);
  EXPECT_DOUBLE_EQ(c.faults.hand_eye.rpy_rad.x(), 0.005);
  EXPECT_DOUBLE_EQ(c.cube.jam_probability, 0.25);
  EXPECT_EQ(c.faults.base_error.arm, effector::Arm::A1);
  EXPECT_DOUBLE_EQ(c.faults.base_error.position_m.x(), 0.002);
  EXPECT_DOUBLE_EQ(c.faults.base_error.rpy_rad.z(), 0.0087);
  EXPECT_DOUBLE_EQ(c.faults.ft.force_bias_n.z(), 3.0);
  EXPECT_DOUBLE_EQ(c.faults.camera.light_scale, 0.5);
  EXPECT_DOUBLE_EQ(c.faults.gripper.friction_scale, 0.3);
}

// A faults file laid over a config: what it names replaces, what it does not name stays (before,
// `--faults` copied only `faults` and `cube.jam_probability`, dropping its jammed turns and
// resetting the config's jam probability to 0).
TEST(SimConfig, AFaultsFileLaidOverAConfigReplacesOnlyWhatItNames) {
  const SimConfig config = parse_sim_config(R"(
cube: {jam_probability: 0.3, mass_kg: 0.12}
faults: {camera: {noise_std: 4}, base_error: {arm: arm2, position_m: [0.002, 0, 0]}}
)");
  const SimConfig c = parse_sim_config(R"(
cube: {jammed_turns: 2, jam_breakaway_factor: 8}
faults: {base_error: {rpy_rad: [0, 0, 0.0087]}, gripper: {friction_scale: 0.5}}
)",
                                       "faults", config);
  EXPECT_DOUBLE_EQ(c.cube.jam_probability, 0.3);
  EXPECT_DOUBLE_EQ(c.cube.mass_kg, 0.12);
  EXPECT_EQ(c.cube.jammed_turns, 2);
  EXPECT_DOUBLE_EQ(c.cube.jam_breakaway_factor, 8.0);
  EXPECT_DOUBLE_EQ(c.faults.camera.noise_std, 4.0);
  EXPECT_EQ(c.faults.base_error.arm, effector::Arm::A2);
  EXPECT_DOUBLE_EQ(c.faults.base_error.position_m.x(), 0.002);
  EXPECT_DOUBLE_EQ(c.faults.base_error.rpy_rad.z(), 0.0087);
  EXPECT_DOUBLE_EQ(c.faults.gripper.friction_scale, 0.5);
  // An empty overlay is the config; its errors name the overlay and the key.
  EXPECT_DOUBLE_EQ(parse_sim_config("", "faults", config).cube.jam_probability, 0.3);
  try {
    (void)parse_sim_config("cube: {jam_probability: 2}", "faults.yaml", config);
    FAIL() << "an out-of-range jam probability was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faults.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cube.jam_probability"), std::string::npos) << e.what();
  }
}

TEST(SimConfig, ReadsTheJawServo) {
  const SimConfig c = parse_sim_config("servo: {gripper_kp: 9000, gripper_kd: 30}");
  EXPECT_DOUBLE_EQ(c.servo.gripper_kp, 9000);
  EXPECT_DOUBLE_EQ(c.servo.gripper_kd, 30);
  EXPECT_DOUBLE_EQ(parse_sim_config("").servo.gripper_kp, ServoConfig{}.gripper_kp);
}

TEST(SimConfig, ReadsObstacleBoxes) {
  const SimConfig c = parse_sim_config(R"(
obstacles:
  - {position_m: [0.1, 0.2, 1.3], size_m: [0.04, 0.06, 0.08]}
  - {position_m: [0, 0, 1], size_m: [0.1, 0.1, 0.1], rpy_rad: [0, 0, 0.5]}
)");
  ASSERT_EQ(c.obstacles.size(), 2u);
  EXPECT_EQ(c.obstacles[1].name, "obstacle1");
  EXPECT_TRUE(c.obstacles[0].T_world_box.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 1.3)));
  EXPECT_TRUE(c.obstacles[0].half_extents_m.isApprox(Eigen::Vector3d(0.02, 0.03, 0.04)));
  EXPECT_NEAR(Eigen::AngleAxisd(c.obstacles[1].T_world_box.linear()).angle(), 0.5, 1e-9);
}

void expect_error(const std::string& yaml, const std::string& key) {
  try {
    parse_sim_config(yaml);
    FAIL() << "accepted: " << yaml;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(SimConfig, ErrorsNameTheKey) {
  expect_error("faults: {ft: {force_noise: 1}}", "faults.ft.force_noise");
  expect_error("cube: {jam_probability: 2}", "cube.jam_probability");
  expect_error("faults: {base_error: {arm: arm3}}", "faults.base_error.arm");
  expect_error("faults: {base_error: {position_m: [1, 2]}}", "faults.base_error.position_m");
  expect_error("servo_period_s: fast", "servo_period_s");
  expect_error("seeed: 1", "seeed");
  expect_error("servo: {gripper_kp: -5}", "servo.gripper_kp");
  expect_error("servo: {kp: 1}", "servo.kp");
  expect_error("faults: {hand_eye: {arm: left}}", "faults.hand_eye.arm");
  expect_error("faults: {hand_eye: {rpy_rad: [0, 0, 1]}}", "faults.hand_eye.rpy_rad[2]");
  expect_error("cube: {size_error_m: 0.01}", "cube.size_error_m");
  expect_error("[1, 2", "not valid YAML");
  expect_error("obstacles: {position_m: [0, 0, 1]}", "obstacles");
  expect_error("obstacles: [{position_m: [0, 0, 1]}]", "obstacles[0]");
  expect_error("obstacles: [{position_m: [0, 0, 1], size_m: [0.1, 0, 0.1]}]",
               "obstacles[0].size_m");
  expect_error("obstacles: [{position_m: [0, 0, 1], size_m: [0.1, 0.1, 0.1], colour: red}]",
               "obstacles[0].colour");
}

}  // namespace
}  // namespace bimanip::sim
