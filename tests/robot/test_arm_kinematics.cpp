#include <gtest/gtest.h>

#include <numbers>

#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ArmKinematics irp6() { return ArmKinematics(test::repo_cell().arms[0]); }

TEST(ArmKinematics, ZeroPoseMatchesTheIrp6Figures) {
  const ArmKinematics k = irp6();
  const Eigen::Isometry3d T = k.T_base_tool(JointVector::Zero());
  // Lower arm up (0.95 + 0.455), forearm 0.67 and wrist 0.19 forward, tool 0.25 beyond.
  EXPECT_TRUE(
      T.translation().isApprox(Eigen::Vector3d(0.67 + 0.19 + 0.25, 0, 0.95 + 0.455), 1e-12));
  // Approach (tool z) along the base x axis.
  EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_NEAR((k.T_base_flange(JointVector::Zero()).translation() - T.translation()).norm(), 0.25,
              1e-12);
  EXPECT_TRUE(k.has_closed_form()) << k.closed_form_unavailable_reason();
}

TEST(ArmKinematics, JacobianMatchesFiniteDifferences) {
  const ArmKinematics k = irp6();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::random_within_limits(k.model(), rng);
    const Jacobian J = k.jacobian(q);
    const Eigen::Isometry3d T0 = k.T_base_tool(q);
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      JointVector qh = q;
      qh[i] += h;
      const Eigen::Isometry3d T1 = k.T_base_tool(qh);
      const Eigen::Vector3d v = (T1.translation() - T0.translation()) / h;
      const Eigen::AngleAxisd d_R(T1.linear() * T0.linear().transpose());
      const Eigen::Vector3d w = d_R.axis() * d_R.angle() / h;
      EXPECT_LT((v - J.col(i).head<3>()).norm(), 1e-5) << "joint " << i;
      EXPECT_LT((w - J.col(i).tail<3>()).norm(), 1e-5) << "joint " << i;
    }
  }
}

// Joint 1 (about the base z) turning at 2 rad/s and speeding up at 3 rad/s^2: the tool point,
// 1.11 m out, has the centripetal w^2 r inward and the tangential alpha r.
TEST(ArmKinematics, AFlangePointsAccelerationIsCentripetalAndTangential) {
  const ArmKinematics k = irp6();
  JointVector qd = JointVector::Zero(), qdd = JointVector::Zero();
  qd[0] = 2.0;
  qdd[0] = 3.0;
  const Eigen::Vector3d p_flange = k.model().T_flange_tool.translation();
  const Eigen::Vector3d a = k.flange_point_acceleration(JointVector::Zero(), qd, qdd, p_flange);
  const double r = k.T_base_tool(JointVector::Zero()).translation().x();
  EXPECT_NEAR(a.x(), -4.0 * r, 1e-3);  // the 10 ms difference is second-order accurate
  EXPECT_NEAR(a.y(), 3.0 * r, 1e-3);
  EXPECT_NEAR(a.z(), 0.0, 1e-9);
}

TEST(ArmKinematics, ClosedFormBranchesAllReproduceThePose) {
  const ArmKinematics k = irp6();
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const JointVector q = test::random_within_limits(k.model(), rng);
    const Eigen::Isometry3d target = k.T_base_tool(q);
    IkFailure failure;
    const auto all = k.inverse_all(target, &failure);
    ASSERT_FALSE(all.empty()) << failure.message;
    bool found_original = false;
    for (const JointVector& s : all) {
      const PoseError e = pose_error(k.T_base_tool(s), target);
      EXPECT_LT(e.position_m, 1e-12);
      EXPECT_LT(e.rotation_rad, 1e-11);
      EXPECT_TRUE(k.within_limits(s));
      found_original = found_original || (s - q).norm() < 1e-8;
    }
    EXPECT_TRUE(found_original) << "trial " << trial;
    const auto nearest = k.inverse_nearest(target, q);
    ASSERT_TRUE(nearest.has_value());
    EXPECT_LT((*nearest - q).norm(), 1e-8);
  }
}

TEST(ArmKinematics, ClosedFormFindsAllEightBranchesWithoutLimits) {
  ArmModel wide = test::repo_cell().arms[0];
  for (auto& j : wide.joints) {
    j.lower_rad = -std::numbers::pi;
    j.upper_rad = std::numbers::pi;
  }
  const ArmKinematics k(wide);
  JointVector q;
  q << 0.3, 0.4, 0.5, -0.6, 0.7, 0.8;
  const auto all = k.inverse_all(k.T_base_tool(q));
  EXPECT_EQ(all.size(), 8u);
  for (std::size_t a = 0; a < all.size(); ++a)
    for (std::size_t b = a + 1; b < all.size(); ++b) EXPECT_GT((all[a] - all[b]).norm(), 1e-3);
}

TEST(ArmKinematics, OutOfReachSaysByHowMuch) {
  const ArmKinematics k = irp6();
  Eigen::Isometry3d far = k.T_base_tool(JointVector::Zero());
  far.translation().x() += 1.0;
  IkFailure failure;
  EXPECT_TRUE(k.inverse_all(far, &failure).empty());
  EXPECT_EQ(failure.reason, IkFailure::Reason::OutOfReach);
  EXPECT_NE(failure.message.find("too far"), std::string::npos) << failure.message;
}

TEST(ArmKinematics, JointLimitFailureNamesTheJoint) {
  const ArmKinematics k = irp6();
  // Reachable by the geometry (joint1 at 175 deg) but beyond joint1's 170 deg limit; every other
  // branch needs joint2 far past its range too.
  JointVector q;
  q << 175 * kDeg, 0.1, 0.2, 0.1, 0.3, 0.2;
  IkFailure failure;
  EXPECT_TRUE(k.inverse_all(k.T_base_tool(q), &failure).empty());
  EXPECT_EQ(failure.reason, IkFailure::Reason::JointLimit);
  EXPECT_NE(failure.message.find("limit"), std::string::npos) << failure.message;
  EXPECT_NE(failure.message.find("joint"), std::string::npos) << failure.message;
}

TEST(ArmKinematics, LimitViolationNamesJointValueAndLimit) {
  const ArmKinematics k = irp6();
  JointVector q = JointVector::Zero();
  EXPECT_TRUE(k.within_limits(q));
  EXPECT_FALSE(k.limit_violation(q).has_value());
  q[2] = 90 * kDeg;
  EXPECT_FALSE(k.within_limits(q));
  const auto why = k.limit_violation(q);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(
      why->find("joint3 = 1.5708 rad (90.00 deg) above its upper limit 1.4835 rad (85.00 deg)"),
      std::string::npos)
      << *why;
}

TEST(ArmKinematics, SingularPosesAreNamed) {
  const ArmKinematics k = irp6();
  JointVector q = JointVector::Zero();
  q[4] = 90 * kDeg;  // joint6 axis turned onto joint4's
  const auto wrist = k.singularity(q);
  ASSERT_TRUE(wrist.has_value());
  EXPECT_NE(wrist->find("wrist singularity"), std::string::npos) << *wrist;
  EXPECT_LT(k.manipulability(q), 1e-9);
  // Elbow: forearm in line with the lower arm.
  JointVector e = JointVector::Zero();
  e[1] = 20 * kDeg;
  e[2] = -90 * kDeg;
  const auto elbow = k.singularity(e);
  ASSERT_TRUE(elbow.has_value());
  EXPECT_NE(elbow->find("elbow singularity"), std::string::npos) << *elbow;
  // A regular pose.
  JointVector r;
  r << 0.1, 0.2, 0.3, -0.4, 0.5, 0.6;
  EXPECT_FALSE(k.singularity(r).has_value());
  EXPECT_GT(k.manipulability(r), 1e-3);
}

TEST(ArmKinematics, NumericSolverConvergesFromANearbyGuess) {
  const ArmKinematics k = irp6();
  std::mt19937_64 rng(3);
  int solved = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = test::random_within_limits(k.model(), rng);
    JointVector guess = q;
    for (int i = 0; i < 6; ++i)
      guess[i] += 0.1 * std::uniform_real_distribution<double>(-1, 1)(rng);
    NumericIkOptions opt;
    opt.random_seed = std::uint64_t(trial);
    IkFailure failure;
    const auto s = k.inverse_numeric(k.T_base_tool(q), guess, opt, &failure);
    if (!s) continue;
    ++solved;
    EXPECT_TRUE(k.within_limits(*s));
    EXPECT_LT(pose_error(k.T_base_tool(*s), k.T_base_tool(q)).position_m, 1e-9);
  }
  EXPECT_GE(solved, 98);
}

TEST(ArmKinematics, RejectsAChainOfTheWrongLength) {
  ArmModel five = test::repo_cell().arms[0];
  five.joints.pop_back();
  EXPECT_THROW(ArmKinematics{five}, std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::robot
