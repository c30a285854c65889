#include <gtest/gtest.h>

#include <array>

#include "bimanip/robot/camera_view.hpp"
#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

// The camera's pose from forward kinematics of the joints found.
Eigen::Isometry3d camera_at(const CellModel& cell, int arm, const JointVector& q) {
  const ArmModel& model = cell.arms[std::size_t(arm)];
  return cell.T_world_base[std::size_t(arm)] * ArmKinematics(model).T_base_flange(q) *
         model.T_flange_camera;
}

TEST(CameraView, LooksAtTheTargetFromTheDistanceAsked) {
  const Eigen::Isometry3d T =
      camera_looking_at(Eigen::Vector3d(0, 0, 1.2), Eigen::Vector3d(-1, 0, 1), 0.3);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0, 0, 1.2)).norm(), 0.3, 1e-12);
  const Eigen::Vector3d to_target = (Eigen::Vector3d(0, 0, 1.2) - T.translation()).normalized();
  EXPECT_NEAR(T.linear().col(2).dot(to_target), 1.0, 1e-12);
  EXPECT_NEAR(T.linear().col(0).z(), 0.0, 1e-12);  // image x horizontal
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

TEST(CameraView, Arm1ReachesTheDefaultCubeViewAndItsCameraLooksAtTheCube) {
  const CellModel& cell = test::repo_cell();
  const auto q = default_cube_view_joints(cell);
  ASSERT_TRUE(q.has_value());
  const Eigen::Isometry3d T = camera_at(cell, 0, *q);
  const Eigen::Vector3d cube = cell.T_world_cube_home.translation();
  EXPECT_NEAR((T.translation() - cube).norm(), 0.3, 1e-6);
  EXPECT_NEAR(T.linear().col(2).dot((cube - T.translation()).normalized()), 1.0, 1e-9);
}

TEST(CameraView, NoneWhenNoDirectionIsReachable) {
  const CellModel& cell = test::repo_cell();
  // 5 m above the cube: out of any arm's reach.
  const std::array<Eigen::Vector3d, 1> up{Eigen::Vector3d::UnitZ()};
  EXPECT_FALSE(
      camera_view_joints(cell, effector::Arm::A1, cell.T_world_cube_home.translation(), 5.0, up));
}

}  // namespace
}  // namespace bimanip::robot
