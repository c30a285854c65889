// The cell built from the repository's config/cell.yaml: MuJoCo's kinematics equals robot/'s.
#include <gtest/gtest.h>

#include <random>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "kociemba_facelets.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;

TEST(CellYaml, MujocoToolPoseEqualsArmKinematics) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  SimCell cell(model, SimConfig{});
  std::mt19937_64 rng(5);
  for (Arm a : effector::kArms) {
    const robot::ArmKinematics kin(model.arms[index(a)]);
    for (int trial = 0; trial < 5; ++trial) {
      robot::JointVector q;
      for (int j = 0; j < 6; ++j) {
        const auto& jm = model.arms[index(a)].joints[j];
        q[j] = std::uniform_real_distribution<double>(jm.lower_rad, jm.upper_rad)(rng);
      }
      cell.set_joint_positions(a, q);
      const Eigen::Isometry3d expected = model.T_world_base[index(a)] * kin.T_base_tool(q);
      const Eigen::Isometry3d got = cell.T_world_tool(a);
      EXPECT_LT((got.translation() - expected.translation()).norm(), 1e-9) << effector::name(a);
      EXPECT_LT(Eigen::AngleAxisd(got.linear().transpose() * expected.linear()).angle(), 1e-9);
    }
  }
}

TEST(CellYaml, ServoHoldsBothArmsAgainstGravity) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  SimCell cell(model, SimConfig{});
  robot::JointVector q;
  q << 0.2, 0.3, 0.4, -0.3, 0.2, 0.5;
  for (Arm a : effector::kArms) cell.set_joint_positions(a, q);
  for (int i = 0; i < 250; ++i) cell.step();
  for (Arm a : effector::kArms) {
    EXPECT_LT((cell.read(a).joints.position - q).cwiseAbs().maxCoeff(), 1e-3) << effector::name(a);
  }
}

TEST(CellYaml, ShownStickersEqualTheCubeLayersFacelets) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  SimCell cell(model, SimConfig{});
  const cube::FaceTurn scramble[] = {
      {cube::Face::F, 1}, {cube::Face::B, 2}, {cube::Face::L, 3}, {cube::Face::U, 1}};
  cell.scramble(scramble);
  const CubeTruth t = cell.cube_truth();
  EXPECT_EQ(t.shown_facelets, cube::to_facelets(t.state));
  EXPECT_EQ(t.shown_facelets, test::kociemba_facelets(t.state));
}

}  // namespace
}  // namespace bimanip::sim
