#include <gtest/gtest.h>

#include <numbers>

#include "bimanip/robot/cube_frames.hpp"
#include "bimanip/robot/pose.hpp"

namespace bimanip::robot {
namespace {

TEST(CubeFrames, TwentyFourDistinctProperRotations) {
  const auto& all = cube_orientations();
  EXPECT_TRUE(all[0].isIdentity());
  for (int i = 0; i < 24; ++i) {
    EXPECT_NEAR(all[std::size_t(i)].determinant(), 1.0, 1e-12);
    EXPECT_TRUE((all[std::size_t(i)] * all[std::size_t(i)].transpose()).isIdentity(1e-12));
    EXPECT_EQ(orientation_index(all[std::size_t(i)]), i);
    for (int j = i + 1; j < 24; ++j)
      EXPECT_FALSE(all[std::size_t(i)].isApprox(all[std::size_t(j)])) << i << " " << j;
  }
}

TEST(CubeFrames, ClosedUnderCompositionAndInverse) {
  const auto& all = cube_orientations();
  for (const auto& a : all) {
    EXPECT_GE(orientation_index(a.transpose()), 0);
    for (const auto& b : all) EXPECT_GE(orientation_index(a * b), 0);
  }
  // A generic rotation is not one of them, and snaps to the nearest one.
  const Eigen::Matrix3d tilted = rotation(Eigen::Vector3d::UnitZ(), 0.1) * all[5];
  EXPECT_EQ(orientation_index(tilted), -1);
  EXPECT_EQ(nearest_orientation(tilted), 5);
}

TEST(CubeFrames, FaceTurnsAreClockwiseSeenFromOutside) {
  // U clockwise seen from above takes the F face's normal (-y) to L (-x)... as Singmaster's U
  // moves the front stickers to the left.
  const Eigen::Matrix3d U = face_turn_rotation(Face::U, 1);
  EXPECT_TRUE((U * face_normal(Face::F)).isApprox(face_normal(Face::L)));
  const Eigen::Matrix3d R = face_turn_rotation(Face::R, 1);
  EXPECT_TRUE((R * face_normal(Face::F)).isApprox(face_normal(Face::U)));  // R takes F up
  for (Face f : kAllFaces) {
    EXPECT_EQ(opposite(opposite(f)), f);
    EXPECT_EQ(face_along(face_normal(f) * 3.0), f);
    EXPECT_TRUE((face_normal(opposite(f)) + face_normal(f)).isZero());
    const Eigen::Matrix3d q = face_turn_rotation(f, 1);
    EXPECT_GE(orientation_index(q), 0);
    EXPECT_TRUE((q * q * q * q).isIdentity(1e-12));
    EXPECT_TRUE(face_turn_rotation(f, 3).isApprox(q.transpose()));
    EXPECT_TRUE(face_turn_rotation(f, -1).isApprox(q.transpose()));
    EXPECT_TRUE((q * face_normal(f)).isApprox(face_normal(f)));  // the axis stays
  }
  EXPECT_DOUBLE_EQ(face_turn_angle(1), -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(face_turn_angle(2, true), std::numbers::pi);
}

TEST(Pose, RpyRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.4, 2.0);
  const Eigen::Isometry3d T = pose_from_xyz_rpy(Eigen::Vector3d(1, 2, 3), rpy);
  EXPECT_TRUE(rpy_of(T.linear()).isApprox(rpy, 1e-12));
  // Yaw alone turns x towards y.
  const Eigen::Isometry3d Y =
      pose_from_xyz_rpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, std::numbers::pi / 2));
  EXPECT_TRUE((Y.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
}

}  // namespace
}  // namespace bimanip::robot
