// The pick-up from the table (task/pick_up.hpp) on the cell of config/cell.yaml.
#include <gtest/gtest.h>

#include <cmath>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/cube_orientation.hpp"
#include "bimanip/task/pick_up.hpp"

namespace bimanip::task {
namespace {

// The cube resting on the default table (its top at 0.75 m) at (x, y), `down` of the six
// face-down rotations, turned by `yaw` about the vertical.
Eigen::Isometry3d on_table(double x, double y, int down, double yaw) {
  const std::array<Eigen::Matrix3d, 6> R{
      Eigen::Matrix3d::Identity(),
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix()};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * R[static_cast<std::size_t>(down)];
  T.translation() << x, y, 0.7785;
  return T;
}

class PickUp : public ::testing::Test {
 protected:
  robot::CellModel cell = robot::load_cell_model(robot::default_cell_path());
  std::array<JointVector, 2> q_now{JointVector::Zero(), JointVector::Zero()};
};

// Over both arms' areas (x 0.2..0.5 m either side, y -0.1..0.1 m), every face down, yaws a
// quarter turn round: each pick-up is the nearer arm's, from above, onto the post at home.
TEST_F(PickUp, TakesTheCubeFromAboveAnywhereInEitherAreaAndPutsItOnThePost) {
  int n = 0;
  for (const double x : {-0.5, -0.35, -0.2, 0.2, 0.35, 0.5})
    for (const double y : {-0.1, 0.0, 0.1})
      for (int down = 0; down < 6; ++down)
        for (const double yaw : {0.0, 0.5, 1.1}) {
          const Eigen::Isometry3d T = on_table(x, y, down, yaw);
          const PickUpPlan p = plan_pick_up(cell, T, q_now);
          const std::string at = ::testing::PrintToString(T.translation().transpose()) + " down " +
                                 std::to_string(down) + " yaw " + std::to_string(yaw);
          ASSERT_EQ(p.steps.size(), 4U) << at;
          EXPECT_EQ(p.arm, x < 0 ? Arm::A1 : Arm::A2) << at;
          EXPECT_EQ(p.steps[0].skill, SkillKind::Reach);
          EXPECT_EQ(p.steps[1].skill, SkillKind::Grasp);
          EXPECT_EQ(p.steps[2].skill, SkillKind::Transfer);
          EXPECT_EQ(p.steps[3].skill, SkillKind::Release);
          // From above, on the face that is up.
          EXPECT_LT(p.steps[0].approach_world.z(), -0.999) << at;
          EXPECT_GT((T.linear() * face_normal(p.grasp.face)).z(), 0.999) << at;
          EXPECT_EQ(p.grasp.type, robot::GraspType::F2);
          // Onto the post at the handling pose, in one of the 24 orientations, never from below.
          EXPECT_TRUE(
              p.T_world_cube_placed.translation().isApprox(cell.T_world_cube_home.translation()));
          EXPECT_TRUE(p.T_world_cube_placed.linear().isApprox(orientation_matrix(p.orientation)));
          EXPECT_LE(p.steps[2].T_world_tool.linear().col(2).z(), 0.1) << at;
          // Through via-points: a route above the cube, a carry, a way back to where it started.
          EXPECT_FALSE(p.steps[0].via.empty()) << at;
          EXPECT_GE(p.steps[2].via.size(), 3U) << at;
          ASSERT_FALSE(p.steps[3].via.empty()) << at;
          EXPECT_TRUE(p.steps[3].via.back().isApprox(q_now[index(p.arm)])) << at;
          ++n;
        }
  EXPECT_EQ(n, 324);
}

// In the middle, 1.05 m from both columns, neither arm reaches from above: named, both arms'
// reasons with the distance.
TEST_F(PickUp, ACubeOutOfBothArmsReachIsRefusedWithTheDistance) {
  try {
    (void)plan_pick_up(cell, on_table(0.0, 0.15, 0, 0.2), q_now);
    FAIL() << "planned a pick-up out of reach";
  } catch (const PickUpError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no arm can take the cube from the table"), std::string::npos) << what;
    EXPECT_NE(what.find("arm1: the cube 1.061 m from its column"), std::string::npos) << what;
    EXPECT_NE(what.find("arm2: the cube 1.061 m from its column"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace bimanip::task
