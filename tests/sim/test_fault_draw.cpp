// A campaign run's faults, drawn from its seed into a faults file that the sim config reads.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "bimanip/robot/pose.hpp"
#include "bimanip/sim/fault_draw.hpp"
#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {
namespace {

const Eigen::Isometry3d kHome =
    robot::pose_from_xyz_rpy(Eigen::Vector3d(0.1, 0.2, 1.3), Eigen::Vector3d(0, 0, 0.4));

SimConfig drawn(FaultClass c, std::uint64_t seed) {
  return parse_sim_config(draw_faults(c, seed, kHome), "drawn faults");
}

double angle(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(robot::pose_from_xyz_rpy(Eigen::Vector3d::Zero(), rpy).linear())
      .angle();
}

TEST(FaultDraw, EveryClassHasANameThatParsesBack) {
  std::set<std::string_view> names;
  for (FaultClass c : all_fault_classes()) {
    EXPECT_EQ(parse_fault_class(name(c)), c);
    names.insert(name(c));
  }
  EXPECT_EQ(names.size(), all_fault_classes().size());
  try {
    (void)parse_fault_class("gremlins");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'gremlins'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("base_error"), std::string::npos);
  }
}

TEST(FaultDraw, TheNominalClassIsTheNominalCell) {
  const SimConfig c = drawn(FaultClass::None, 5);
  EXPECT_TRUE(c.faults.base_error.position_m.isZero());
  EXPECT_DOUBLE_EQ(c.cube.jam_probability, 0.0);
  EXPECT_FALSE(c.cube.T_world_cube.has_value());
}

TEST(FaultDraw, ASeedReproducesItsDrawAndAnotherSeedDrawsAnother) {
  for (FaultClass c : all_fault_classes())
    EXPECT_EQ(draw_faults(c, 42, kHome), draw_faults(c, 42, kHome)) << name(c);
  EXPECT_NE(draw_faults(FaultClass::BaseError, 42, kHome),
            draw_faults(FaultClass::BaseError, 43, kHome));
}

// Calibration errors are drawn at their bound, in directions that cover both arms and all axes.
TEST(FaultDraw, CalibrationErrorsAreAtTheirBoundOnEitherArm) {
  std::set<effector::Arm> base_arms, eye_arms;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SimConfig b = drawn(FaultClass::BaseError, seed);
    EXPECT_NEAR(b.faults.base_error.position_m.norm(), 0.002, 1e-8);
    EXPECT_NEAR(angle(b.faults.base_error.rpy_rad), 0.5 * M_PI / 180, 1e-8);
    base_arms.insert(b.faults.base_error.arm);
    const SimConfig h = drawn(FaultClass::HandEye, seed);
    EXPECT_NEAR(h.faults.hand_eye.position_m.norm(), 0.001, 1e-8);
    EXPECT_NEAR(angle(h.faults.hand_eye.rpy_rad), 0.3 * M_PI / 180, 1e-8);
    eye_arms.insert(h.faults.hand_eye.arm);
  }
  EXPECT_EQ(base_arms.size(), 2u);
  EXPECT_EQ(eye_arms.size(), 2u);
}

TEST(FaultDraw, ScaleFactorsStayInTheirRanges) {
  const CubeConfig nominal;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SimConfig cam = drawn(FaultClass::Camera, seed);
    EXPECT_GE(cam.faults.camera.noise_std, 0.0);
    EXPECT_LE(cam.faults.camera.noise_std, 8.0);
    EXPECT_GE(cam.faults.camera.light_scale, 0.5);
    EXPECT_LE(cam.faults.camera.light_scale, 1.3);
    const double jaw = drawn(FaultClass::JawFriction, seed).faults.gripper.friction_scale;
    EXPECT_GE(jaw, 0.5);
    EXPECT_LE(jaw, 1.5);
    const CubeConfig cube = drawn(FaultClass::CubeMechanics, seed).cube;
    EXPECT_LE(std::abs(cube.size_error_m), 0.0005);
    EXPECT_GE(cube.breakaway_torque_nm, 0.7 * nominal.breakaway_torque_nm - 1e-12);
    EXPECT_LE(cube.breakaway_torque_nm, 1.5 * nominal.breakaway_torque_nm + 1e-12);
    const ForceTorqueFault ft = drawn(FaultClass::ForceTorque, seed).faults.ft;
    EXPECT_LE(ft.force_bias_n.cwiseAbs().maxCoeff(), 2.0);
    EXPECT_GT(ft.force_bias_n.norm() + ft.force_noise_n, 0.0);
  }
  EXPECT_DOUBLE_EQ(drawn(FaultClass::Jams, 3).cube.jam_probability, 0.3);
}

// The cube stands 5 mm beside its handling pose, turned 3 degrees about the vertical.
TEST(FaultDraw, TheCubeStandsFiveMillimetresAndThreeDegreesOff) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SimConfig c = drawn(FaultClass::CubePose, seed);
    ASSERT_TRUE(c.cube.T_world_cube.has_value());
    const Eigen::Isometry3d& T = *c.cube.T_world_cube;
    const Eigen::Vector3d d = T.translation() - kHome.translation();
    EXPECT_NEAR(d.head<2>().norm(), 0.005, 1e-8);
    EXPECT_NEAR(d.z(), 0.0, 1e-9);
    const Eigen::AngleAxisd turn(T.linear() * kHome.linear().transpose());
    EXPECT_NEAR(turn.angle(), 3 * M_PI / 180, 1e-7);
    EXPECT_NEAR(std::abs(turn.axis().z()), 1.0, 1e-6);
  }
}

}  // namespace
}  // namespace bimanip::sim
