// The cell's arms, servo, gripper and sensors.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "bimanip/sim/sim_cell.hpp"
#include "cell_fixture.hpp"
#include "sim/mjcf_generator.hpp"
#include "sim/mujoco_errors.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;

void run(SimCell& cell, double seconds) {
  const int n = static_cast<int>(seconds / cell.servo_period_s() + 0.5);
  for (int i = 0; i < n; ++i) cell.step();
}

double distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() +
         Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(SimCell, MjcfLoadsAndNamesItsParts) {
  const SimCell cell(test::irp6_like_cell(), SimConfig{});
  EXPECT_NE(cell.mjcf().find("<compiler angle=\"radian\" autolimits=\"true\""), std::string::npos);
  EXPECT_DOUBLE_EQ(cell.servo_period_s(), 0.002);
  const auto cams = cell.cameras();
  ASSERT_EQ(cams.size(), 5u);  // global, cell, closeup and the two eyes
  EXPECT_EQ(cams[0].name, "global");
  EXPECT_GT(cams[0].intrinsics.fx, 100.0);
}

TEST(SimCell, RejectsAModelItCannotSimulate) {
  robot::CellModel cell = test::irp6_like_cell();
  cell.arms[1].joints[3].axis.setZero();
  try {
    SimCell bad(cell, SimConfig{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arm2 joint 4"), std::string::npos) << e.what();
  }
}

TEST(SimCell, MujocoToolPoseMatchesTheChainFk) {
  const robot::CellModel model = test::irp6_like_cell();
  SimCell cell(model, SimConfig{});
  test::Joints q;
  q << 0.3, -0.4, 0.7, 1.1, -0.6, 0.9;
  for (Arm a : effector::kArms) {
    cell.set_joint_positions(a, q);
    const Eigen::Isometry3d expected =
        model.T_world_base[index(a)] * test::chain_fk(model.arms[index(a)], q);
    EXPECT_LT(distance(cell.T_world_tool(a), expected), 1e-9) << effector::name(a);
  }
}

TEST(SimCell, ServoTracksAJointStep) {
  SimCell cell(test::irp6_like_cell(), SimConfig{});
  const test::Joints q0 = test::horizontal_tool_pose();
  cell.set_joint_positions(Arm::A1, q0);
  effector::ArmCommand cmd;
  cmd.position = q0;
  cmd.position[0] += 0.1;
  cmd.position[4] -= 0.1;
  cell.write(Arm::A1, cmd);
  run(cell, 0.05);
  const double early = std::abs(cell.read(Arm::A1).joints.position[0] - q0[0]);
  EXPECT_GT(early, 0.01);  // it moves, but not instantly
  run(cell, 1.0);
  const effector::JointState& js = cell.read(Arm::A1).joints;
  EXPECT_NEAR(js.position[0], q0[0] + 0.1, 2e-3);
  EXPECT_NEAR(js.position[4], q0[4] - 0.1, 2e-3);
  EXPECT_NEAR(js.position[1], q0[1], 2e-3);  // gravity is compensated
  EXPECT_LT(js.velocity.norm(), 0.01);
  EXPECT_NEAR(cell.time_s(), 1.05, 1e-9);
}

TEST(SimCell, WristReadsTheGrippersWeightAtRest) {
  SimCell cell(test::irp6_like_cell(), SimConfig{});
  const test::Joints q = test::horizontal_tool_pose();
  cell.set_joint_positions(Arm::A1, q);
  run(cell, 0.3);
  const effector::Wrench w = cell.read(Arm::A1).wrist;
  // The sensor frame is the tool's orientation here; express the reading in the world.
  const robot::CellModel model = test::irp6_like_cell();
  Eigen::Isometry3d T_base_flange =
      test::chain_fk(model.arms[0], q) * model.arms[0].T_flange_tool.inverse();
  const Eigen::Matrix3d R_world_sensor =
      (model.T_world_base[0] * T_base_flange * model.arms[0].T_flange_sensor).linear();
  const Eigen::Vector3d f_world = R_world_sensor * w.force;
  const double weight = cell.gripper_mass_kg() * 9.81;
  EXPECT_GT(cell.gripper_mass_kg(), 1.3);  // housing 1.2 kg + two 0.1 kg jaws
  EXPECT_NEAR(f_world.z(), -weight, 0.02 * weight);
  EXPECT_NEAR(f_world.head<2>().norm(), 0.0, 0.02 * weight);
  EXPECT_GT(w.torque.norm(), 0.05);  // the gripper's centre of mass is off the sensor
}

TEST(SimCell, FtBiasAndNoiseAreInjected) {
  SimConfig config;
  config.faults.ft.force_bias_n = Eigen::Vector3d(5, 0, 0);
  config.faults.ft.force_noise_n = 0.5;
  SimCell noisy(test::irp6_like_cell(), config);
  SimCell clean(test::irp6_like_cell(), SimConfig{});
  double diff = 0, sq = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    noisy.step();
    clean.step();
    const double dx = noisy.read(Arm::A1).wrist.force.x() - clean.read(Arm::A1).wrist.force.x();
    diff += dx;
    sq += dx * dx;
  }
  EXPECT_NEAR(diff / n, 5.0, 0.2);
  EXPECT_NEAR(std::sqrt(sq / n - (diff / n) * (diff / n)), 0.5, 0.1);
}

// The cube between arm 1's open jaws, turned 45 degrees about the approach so that the jaws
// close along a face diagonal (robot/grasp.hpp); no post (it would stand on an edge).
SimConfig cube_in_arm1_gripper(const robot::CellModel& model) {
  SimConfig config;
  config.cube.on_pedestal = false;
  Eigen::Isometry3d T =
      model.T_world_base[0] * test::chain_fk(model.arms[0], test::horizontal_tool_pose());
  T.linear() =
      T.linear() * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  config.cube.T_world_cube = T;
  return config;
}

// The V-grooves take two opposite cube edges: the jaws stop at the face diagonal, and each
// groove's two faces press sqrt(2) times the jaw force between them.
TEST(SimCell, GripperClosesOnTheCubeAndThePadsFeelIt) {
  const robot::CellModel model = test::irp6_like_cell();
  SimCell cell(model, cube_in_arm1_gripper(model));
  cell.set_joint_positions(Arm::A1, test::horizontal_tool_pose());
  cell.debug_twist_layer(cube::Face::U, 0.0, /*hold_core=*/true);  // pins the cube
  run(cell, 0.2);
  EXPECT_FALSE(cell.read(Arm::A1).gripper.jaw_contact[0]);
  EXPECT_NEAR(cell.read(Arm::A1).gripper.width_m, 0.091, 1e-3);
  effector::ArmCommand cmd;
  cmd.position = test::horizontal_tool_pose();
  cmd.gripper_width_m = 0.04;  // closes until the cube stops it
  cmd.gripper_max_force_n = 30.0;
  cell.write(Arm::A1, cmd);
  run(cell, 0.5);
  const effector::GripperState& g = cell.read(Arm::A1).gripper;
  EXPECT_TRUE(g.jaw_contact[0]);
  EXPECT_TRUE(g.jaw_contact[1]);
  EXPECT_NEAR(g.width_m, model.cube_size_m * std::sqrt(2.0), 1.5e-3);
  EXPECT_NEAR(g.force_n, 30.0, 0.5);
  EXPECT_NEAR(g.jaw_normal_force_n[0], 30.0 * std::sqrt(2.0), 3.0);
  EXPECT_NEAR(g.jaw_normal_force_n[1], 30.0 * std::sqrt(2.0), 3.0);
  EXPECT_FALSE(cell.read(Arm::A2).gripper.jaw_contact[0]);
}

TEST(SimCell, CalibrationErrorMovesTheRealBase) {
  const robot::CellModel model = test::irp6_like_cell();
  SimConfig config;
  config.faults.base_error.arm = Arm::A2;
  config.faults.base_error.position_m = Eigen::Vector3d(0.002, 0, 0);
  config.faults.base_error.rpy_rad = Eigen::Vector3d(0, 0, 0.5 * M_PI / 180);
  SimCell cell(model, config);
  const test::Joints q = test::horizontal_tool_pose();
  cell.set_joint_positions(Arm::A2, q);
  cell.set_joint_positions(Arm::A1, q);
  const Eigen::Isometry3d nominal2 = model.T_world_base[1] * test::chain_fk(model.arms[1], q);
  const Eigen::Isometry3d nominal1 = model.T_world_base[0] * test::chain_fk(model.arms[0], q);
  // Arm 2's tool is off by the 2 mm shift plus 0.5 deg of yaw over its ~1.2 m reach; arm 1 is not.
  const double err = (cell.T_world_tool(Arm::A2).translation() - nominal2.translation()).norm();
  EXPECT_GT(err, 0.007);
  EXPECT_LT(err, 0.015);
  EXPECT_LT((cell.T_world_tool(Arm::A1).translation() - nominal1.translation()).norm(), 1e-9);
  EXPECT_LT(distance(cell.real_base_pose(Arm::A2) * test::chain_fk(model.arms[1], q),
                     cell.T_world_tool(Arm::A2)),
            1e-9);
}

// The hand-eye fault moves only the faulty arm's real camera, by the error in the camera frame.
TEST(SimCell, HandEyeErrorMovesTheRealEyeCamera) {
  const robot::CellModel model = test::irp6_like_cell();
  SimConfig config;
  config.faults.hand_eye.arm = Arm::A1;
  config.faults.hand_eye.position_m = Eigen::Vector3d(0.001, 0, 0);
  config.faults.hand_eye.rpy_rad = Eigen::Vector3d(0, 0.3 * M_PI / 180, 0);
  const SimCell nominal(model, SimConfig{});
  const SimCell faulty(model, config);
  const auto camera = [](const SimCell& cell, const std::string& name) {
    for (const effector::CameraInfo& c : cell.cameras())
      if (c.name == name) return c.T_world_camera;
    ADD_FAILURE() << "no camera " << name;
    return Eigen::Isometry3d::Identity();
  };
  const Eigen::Isometry3d moved =
      camera(nominal, "arm1_eye").inverse() * camera(faulty, "arm1_eye");
  EXPECT_NEAR(moved.translation().x(), 0.001, 1e-6);
  EXPECT_NEAR(moved.translation().tail<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR(Eigen::AngleAxisd(moved.linear()).angle(), 0.3 * M_PI / 180, 1e-6);
  EXPECT_LT(distance(camera(nominal, "arm2_eye"), camera(faulty, "arm2_eye")), 1e-9);
}

// The cube's real edge is the model's plus the configured error: its collision slabs grow.
TEST(SimCell, CubeSizeErrorMakesTheRealCubeLarger) {
  const auto slab = [](double error_m) {
    SimConfig config;
    config.cube.size_error_m = error_m;
    const std::string xml = SimCell(test::irp6_like_cell(), config).mjcf();
    const std::string key = "name=\"cube_mid_z\" type=\"box\" size=\"";
    const std::size_t at = xml.find(key);
    EXPECT_NE(at, std::string::npos);
    return std::stod(xml.substr(at + key.size()));  // the slab's half edge across the axis
  };
  EXPECT_NEAR(slab(0.0005) - slab(0.0), 0.00025, 1e-9);
  EXPECT_NEAR(slab(-0.0005) - slab(0.0), -0.00025, 1e-9);
}

TEST(SimCell, RejectsNonFiniteCommands) {
  SimCell cell(test::irp6_like_cell(), SimConfig{});
  effector::ArmCommand cmd;
  cmd.position[2] = std::nan("");
  EXPECT_THROW(cell.write(Arm::A2, cmd), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::sim

namespace bimanip::sim {
namespace {

TEST(MujocoErrors, BecomeExceptionsInsteadOfWaitingForEnter) {
  install_mujoco_handlers();
  EXPECT_THROW(mju_error("simulated failure"), std::runtime_error);
  mju_warning("a warning is logged and returns");
}

}  // namespace
}  // namespace bimanip::sim
