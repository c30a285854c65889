#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "bimanip/robot/grasp.hpp"
#include "bimanip/robot/grasp_id.hpp"
#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

TEST(GraspId, IndexRoundTrips) {
  for (int i = 0; i < kGrasps; ++i) EXPECT_EQ(grasp_index(grasp_from_index(i)), i);
  EXPECT_THROW((void)grasp_from_index(-1), std::out_of_range);
  EXPECT_THROW((void)grasp_from_index(kGrasps), std::out_of_range);
}

TEST(GraspId, NameIsTypeFaceRoll) {
  EXPECT_EQ(grasp_name({.type = GraspType::F2, .face = Face::R, .roll = 2}), "f2@R/r2");
  EXPECT_EQ(grasp_name({.type = GraspType::F1, .face = Face::D, .roll = 0}), "f1@D/r0");
}

TEST(GraspId, JawDiagonalLiesInTheFaceAndNamesItsRoll) {
  for (Face face : kAllFaces)
    for (int roll = 0; roll < 4; ++roll) {
      const Eigen::Vector3i d = jaw_diagonal({.face = face, .roll = roll});
      EXPECT_EQ(d.dot(face_normal(face).cast<int>()), 0);
      EXPECT_EQ(d.cwiseAbs().sum(), 2);
      EXPECT_EQ(roll_along(face, d), roll);
      // A clockwise quarter turn of the layer (seen from outside the face) lowers the roll by 1.
      const Eigen::Vector3d turned = face_turn_rotation(face, 1) * d.cast<double>();
      EXPECT_TRUE(turned.isApprox(
          jaw_diagonal({.face = face, .roll = (roll + 3) % 4}).cast<double>(), 1e-12));
    }
  EXPECT_THROW((void)roll_along(Face::U, Eigen::Vector3i(1, 0, 1)), std::invalid_argument);
}

TEST(GraspId, EveryGraspFrameClosesTheJawsAlongItsDiagonal) {
  const GraspGeometry geometry = GraspGeometry(test::repo_cell());
  const auto all = all_grasps(geometry);
  ASSERT_EQ(all.size(), std::size_t(kGrasps));
  std::set<int> indices;
  for (const Grasp& g : all) {
    indices.insert(grasp_index(g.id));
    const Eigen::Vector3d y = g.T_cube_feature.linear().col(1);
    EXPECT_TRUE(y.isApprox(jaw_diagonal(g.id).cast<double>() / std::sqrt(2.0), 1e-12))
        << grasp_name(g.id);
    EXPECT_EQ(make_grasp(g.id, geometry).T_cube_feature.matrix(), g.T_cube_feature.matrix());
  }
  EXPECT_EQ(indices.size(), std::size_t(kGrasps));
}

}  // namespace
}  // namespace bimanip::robot
