#include <gtest/gtest.h>

#include <numbers>

#include "bimanip/robot/grasp_feasibility.hpp"
#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

const CellKinematics& cell() {
  static const CellKinematics c(test::repo_cell());
  return c;
}
GraspGeometry geometry() { return GraspGeometry(cell().model()); }

Eigen::Isometry3d cube_at_home(int orientation) {
  Eigen::Isometry3d T = cell().model().T_world_cube_home;
  T.linear() = cube_orientations()[std::size_t(orientation)];
  return T;
}

TEST(Grasp, FortyEightDistinctGraspsOnTheEdges) {
  const GraspGeometry g = geometry();
  const auto all = all_grasps(g);
  ASSERT_EQ(all.size(), 48u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Eigen::Isometry3d& T = all[i].T_cube_feature;
    EXPECT_TRUE((T.linear().transpose() * T.linear()).isIdentity(1e-12));
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
    // Approach into the cube along the face's inward normal; jaws close along a face diagonal.
    EXPECT_TRUE(T.linear().col(2).isApprox(-face_normal(all[i].id.face)));
    const Eigen::Vector3d y = T.linear().col(1);
    EXPECT_NEAR(y.cwiseAbs().maxCoeff(), std::sqrt(0.5), 1e-12);
    // The jaw pads touch the two edges at +-diagonal/2 from the axis.
    EXPECT_NEAR(all[i].jaw_opening_m, 0.057 * std::sqrt(2.0), 1e-12);
    for (std::size_t j = i + 1; j < all.size(); ++j)
      EXPECT_FALSE(T.isApprox(all[j].T_cube_feature) && all[i].id.type == all[j].id.type)
          << i << " " << j;
  }
  // f1 reaches one layer deep, f2 two (minus the clearance): tips at s/6 - c and -s/6 - c
  // from the centre, measured along the face normal.
  const Grasp f1 = make_grasp({.type = GraspType::F1, .face = Face::U, .roll = 0}, g);
  const Grasp f2 = make_grasp({.type = GraspType::F2, .face = Face::U, .roll = 0}, g);
  const double tip1 = (f1.T_cube_feature * Eigen::Vector3d(0, 0, 0.5 * g.jaw_depth_m)).z();
  const double tip2 = (f2.T_cube_feature * Eigen::Vector3d(0, 0, 0.5 * g.jaw_depth_m)).z();
  EXPECT_NEAR(tip1, 0.057 / 6 + g.clearance_m, 1e-12);
  EXPECT_NEAR(tip2, 0.057 / 2 - g.jaw_depth_m, 1e-12);  // the 30 mm jaws fit in two layers
  EXPECT_EQ(grasp_name(f1.id), "f1@U/r0");
}

TEST(GraspFeasibility, FacesAlongTheArmsAreTurnableAtHome) {
  const GraspFeasibility feasibility(cell());
  const Eigen::Isometry3d T = cube_at_home(0);
  // Arms stand on the world x axis: R (+x) and L (-x) face them.
  for (Face face : {Face::R, Face::L}) {
    int feasible = 0;
    for (const auto& pair : turn_grasp_pairs(face, geometry())) {
      const GraspCheck r = feasibility.check_turn(T, pair, 1);
      if (!r.feasible()) continue;
      ++feasible;
      // Both arms really hold their grasp, and the chain closes (eq. 5).
      const int turner = 1 - pair.holder_arm;
      std::array<Eigen::Isometry3d, 2> features;
      features[std::size_t(pair.holder_arm)] = pair.holder.T_cube_feature;
      features[std::size_t(turner)] = pair.turner.T_cube_feature;
      EXPECT_LT(loop_closure_residual(cell(), r.q, features).norm(), 1e-9);
      EXPECT_GE(r.clearance_m, 0.005);
      // After the turn (joint 6 by -90 deg about the face normal) the turner holds the turned
      // layer: the residual with the turned feature is zero again.
      std::array<JointVector, 2> q_end = r.q;
      const ArmKinematics& k = cell().arm(turner);
      const Eigen::Vector3d axis6 = cell().T_world_base(turner).linear() *
                                    k.T_base_joints(r.q[std::size_t(turner)])[5].linear() *
                                    k.model().joints[5].axis;
      const double c = axis6.dot(T.linear() * face_normal(face));
      q_end[std::size_t(turner)][5] += face_turn_angle(1) * c;
      features[std::size_t(turner)] = turned_feature(pair.turner, face_turn_angle(1));
      EXPECT_LT(loop_closure_residual(cell(), q_end, features).norm(), 1e-9);
      EXPECT_GT(loop_closure_residual(cell(), r.q, features).norm(), 0.1);
    }
    EXPECT_GT(feasible, 0) << face_letter(face);
  }
}

TEST(GraspFeasibility, EveryFaceIsTurnableInAThirdOfTheOrientations) {
  // A face can be turned when it looks along the line between the arms (at +x or -x): 8 of the
  // 24 orientations put it there.
  const GraspFeasibility feasibility(cell());
  for (Face face : kAllFaces) {
    int orientations = 0;
    for (int o = 0; o < 24; ++o) {
      bool any = false;
      for (const auto& pair : turn_grasp_pairs(face, geometry()))
        if (feasibility.check_turn(cube_at_home(o), pair, 2).feasible()) {
          any = true;
          break;
        }
      const Eigen::Vector3d n = cube_orientations()[std::size_t(o)] * face_normal(face);
      EXPECT_EQ(any, std::abs(n.x()) > 0.5) << face_letter(face) << " orientation " << o;
      orientations += any ? 1 : 0;
    }
    EXPECT_EQ(orientations, 8) << face_letter(face);
  }
}

TEST(GraspFeasibility, FaceAwayFromTheArmsIsOutOfReach) {
  const GraspFeasibility feasibility(cell());
  // D (-z): one gripper would come from above the cube, 0.44 m of wrist and tool above it.
  const auto pairs = turn_grasp_pairs(Face::D, geometry());
  const GraspCheck r = feasibility.check_turn(cube_at_home(0), pairs.front(), 1);
  ASSERT_FALSE(r.feasible());
  EXPECT_TRUE(r.reason == GraspCheck::Reason::OutOfReach ||
              r.reason == GraspCheck::Reason::JointLimit);
  EXPECT_NE(r.message.find("arm1"), std::string::npos) << r.message;
}

TEST(GraspFeasibility, StackedJawsLeaveTheHandComputedGap) {
  // Holder f2 from L (arm1) and turner f1 from R (arm2) on the same diagonal: their jaws sit on
  // the same two edges. Turner tips 5 mm short of the middle layer (s/6 + 5 mm = 14.5 mm from
  // the centre), holder tips 1.5 mm past the centre (30 mm jaws from the far face); capsule
  // ends lie one jaw radius (6 mm) inside the tips: gap 14.5 + 6 + 6 - 1.5 = 25 mm between the
  // segments, 25 - 12 = 13 mm between the surfaces.
  const Grasp holder = make_grasp({.type = GraspType::F2, .face = Face::L, .roll = 3}, geometry());
  const Grasp turner = make_grasp({.type = GraspType::F1, .face = Face::R, .roll = 0}, geometry());
  const GraspCheck r = GraspFeasibility(cell()).check(cube_at_home(0), {&holder, &turner});
  ASSERT_TRUE(r.feasible()) << r.message;
  EXPECT_NEAR(r.clearance_m, 0.013, 1e-9);
  // Demand 20 mm and the same pair collides, jaw against jaw.
  const GraspCheck strict = GraspFeasibility(cell(), {.min_clearance_m = 0.02})
                                .check(cube_at_home(0), {&holder, &turner});
  ASSERT_FALSE(strict.feasible());
  EXPECT_EQ(strict.reason, GraspCheck::Reason::Collision);
  EXPECT_NE(strict.message.find("arm1 jaw"), std::string::npos) << strict.message;
  EXPECT_NE(strict.message.find("arm2 jaw"), std::string::npos) << strict.message;
  // On the other diagonal the jaws are a quarter turn apart: more room.
  const Grasp other = make_grasp({.type = GraspType::F2, .face = Face::L, .roll = 0}, geometry());
  const GraspCheck crossed = GraspFeasibility(cell()).check(cube_at_home(0), {&other, &turner});
  ASSERT_TRUE(crossed.feasible()) << crossed.message;
  EXPECT_GT(crossed.clearance_m, 0.03);
}

TEST(GraspFeasibility, JointSixRangeLimitsTheTurnDirection) {
  const GraspFeasibility feasibility(cell());
  // Joint 6 spans -165..168 deg: from a grasp at +-135 deg only one quarter-turn direction fits.
  int one_way = 0;
  for (const auto& pair : turn_grasp_pairs(Face::R, geometry())) {
    const GraspCheck cw = feasibility.check_turn(cube_at_home(0), pair, 1);
    const GraspCheck ccw = feasibility.check_turn(cube_at_home(0), pair, 3);
    if (cw.feasible() == ccw.feasible()) continue;
    ++one_way;
    const GraspCheck& bad = cw.feasible() ? ccw : cw;
    EXPECT_EQ(bad.reason, GraspCheck::Reason::TurnLimit);
    EXPECT_NE(bad.message.find("joint6 would turn from"), std::string::npos) << bad.message;
  }
  EXPECT_GT(one_way, 0);
}

TEST(GraspFeasibility, JawsTooNarrowAreRejected) {
  CellModel small = test::repo_cell();
  small.arms[1].gripper.max_width_m = 0.07;
  const CellKinematics narrow(small);
  const GraspFeasibility feasibility(narrow);
  const auto pair = turn_grasp_pairs(Face::R, geometry()).front();
  const GraspCheck r = feasibility.check_turn(cube_at_home(0), pair, 1);
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.reason, GraspCheck::Reason::JawWidth);
  EXPECT_NE(r.message.find("arm2"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace bimanip::robot
