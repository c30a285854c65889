// The test plant's dynamics: servo response, gripper force, F/T at rest, grip and slip, the face.
#include <gtest/gtest.h>

#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"

using namespace bimanip;
using effector::Arm;

namespace {
robot::CellModel cell() { return robot::load_cell_model(robot::default_cell_path()); }

// Tool pose in an arm's base: jaw centre `x` along the base x axis at cube height, approach +x.
Eigen::Isometry3d T_base_tool_at(double x, double z = 1.2) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(2) = Eigen::Vector3d::UnitX();
  T.linear().col(1) = Eigen::Vector3d::UnitY();
  T.linear().col(0) = Eigen::Vector3d::UnitY().cross(Eigen::Vector3d::UnitX());
  T.translation() = Eigen::Vector3d(x, 0, z);
  return T;
}

void run(plant::PlantCell& p, double seconds) {
  const int n = static_cast<int>(seconds / p.servo_period_s());
  for (int i = 0; i < n; ++i) p.step();
}

effector::ArmCommand hold_at(const plant::PlantCell& p, Arm arm, double width, double force) {
  effector::ArmCommand c;
  c.position = p.read(arm).joints.position;
  c.gripper_width_m = width;
  c.gripper_max_force_n = force;
  return c;
}
}  // namespace

TEST(PlantCell, JointServoTracksAStepWithoutOvershootPastTheLimit) {
  plant::PlantCell p(cell());
  const auto q0 =
      p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(0.9), effector::JointVector::Zero());
  ASSERT_TRUE(q0);
  p.set_joint_positions(Arm::A1, *q0);
  effector::ArmCommand c = hold_at(p, Arm::A1, 0.09, 20);
  c.position[0] += 0.05;
  p.write(Arm::A1, c);
  run(p, 0.02);
  const double early = p.read(Arm::A1).joints.position[0] - (*q0)[0];
  EXPECT_GT(early, 0.0);
  EXPECT_LT(early, 0.05);  // second-order: it takes time
  run(p, 0.5);
  EXPECT_NEAR(p.read(Arm::A1).joints.position[0], c.position[0], 1e-4);
}

TEST(PlantCell, WristReadsTheGripperWeightAtRest) {
  plant::PlantConfig cfg;
  plant::PlantCell p(cell(), cfg);
  const auto q0 =
      p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(0.9), effector::JointVector::Zero());
  p.set_joint_positions(Arm::A1, *q0);
  EXPECT_NEAR(p.read(Arm::A1).wrist.force.norm(), cfg.gripper_mass_kg * 9.81, 1e-9);
}

TEST(PlantCell, GripperSqueezesTheCubeWithTheCommandedForceAndCarriesIt) {
  plant::PlantCell p(cell());
  const double x_grasp = 1.05 - 0.019;  // jaw centre in the cube's -x layer
  const auto q =
      p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(x_grasp), effector::JointVector::Zero());
  ASSERT_TRUE(q);
  p.set_joint_positions(Arm::A1, *q);
  p.write(Arm::A1, hold_at(p, Arm::A1, 0.053, 30.0));
  run(p, 1.0);
  const auto& g = p.read(Arm::A1).gripper;
  EXPECT_TRUE(g.jaw_contact[0] && g.jaw_contact[1]);
  EXPECT_NEAR(g.jaw_normal_force_n[0], 30.0, 1.0);
  EXPECT_NEAR(g.width_m, 0.057 - 2 * 30.0 / 2e4, 2e-4);
  EXPECT_TRUE(p.holding(Arm::A1));
  // Lift 3 cm: the holder lets go and the cube comes along, its weight now on the wrist.
  const Eigen::Vector3d z0 = p.T_world_cube().translation();
  const auto q_up = p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(x_grasp, 1.23), *q);
  effector::ArmCommand up = hold_at(p, Arm::A1, 0.053, 30.0);
  up.position = *q_up;
  p.write(Arm::A1, up);
  run(p, 1.0);
  EXPECT_NEAR(p.T_world_cube().translation().z() - z0.z(), 0.03, 0.003);
  EXPECT_NEAR(p.contact_wrench(Arm::A1).force.z(), -0.1 * 9.81, 0.05);
}

TEST(PlantCell, LowFrictionJawsLetTheCubeSlipOut) {
  plant::PlantConfig cfg;
  cfg.jaw_friction = 0.01;  // mu N = 0.6 N < the cube's weight with 30 N per pad
  plant::PlantCell p(cell(), cfg);
  const double x_grasp = 1.05 - 0.019;
  const auto q =
      p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(x_grasp), effector::JointVector::Zero());
  p.set_joint_positions(Arm::A1, *q);
  p.write(Arm::A1, hold_at(p, Arm::A1, 0.053, 30.0));
  run(p, 1.0);
  effector::ArmCommand up = hold_at(p, Arm::A1, 0.053, 30.0);
  up.position = *p.kinematics(Arm::A1).inverse_nearest(T_base_tool_at(x_grasp, 1.25), *q);
  p.write(Arm::A1, up);
  run(p, 2.0);
  EXPECT_FALSE(p.holding(Arm::A1));
  EXPECT_FALSE(p.read(Arm::A1).gripper.jaw_contact[0]);
  EXPECT_LT(p.T_world_cube().translation().z(), 1.2);  // it fell
}

TEST(PlantCell, CameraShowsTheCubeAsARedSquare) {
  plant::PlantCell p(cell());
  effector::CameraInfo info;
  const auto img = p.capture("global", &info);
  ASSERT_EQ(img.rgb.size(), 640u * 480u * 3u);
  // The cube top at z 1.2285 is 0.9715 m below the camera: 0.057 m spans ~35 px around the centre.
  const std::uint8_t* centre = &img.rgb[(240 * 640 + 320) * 3];
  EXPECT_EQ(centre[0], 210);
  EXPECT_EQ(img.rgb[(240 * 640 + 360) * 3], 60);
  EXPECT_THROW(p.capture("nope"), std::invalid_argument);
}
