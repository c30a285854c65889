#include <gtest/gtest.h>

#include "bimanip/control/cartesian_trajectory.hpp"
#include "bimanip/control/joint_trajectory.hpp"

using namespace bimanip::control;

TEST(TrapezoidalProfile, RespectsLimitsAndEndsAtRest) {
  for (double d : {0.01, 0.5, 3.0}) {
    const TrapezoidalProfile p(d, 1.0, 2.0);
    const double dt = 1e-4;
    double prev_v = 0;
    for (double t = 0; t <= p.duration() + 0.01; t += dt) {
      const auto s = p.sample(t);
      EXPECT_LE(s.v, 1.0 + 1e-9);
      EXPECT_LE(std::abs(s.v - prev_v) / dt, 2.0 + 1e-6) << "d " << d << " t " << t;
      EXPECT_GE(s.s, -1e-12);
      EXPECT_LE(s.s, d + 1e-12);
      prev_v = s.v;
    }
    EXPECT_DOUBLE_EQ(p.sample(p.duration()).s, d);
    EXPECT_EQ(p.sample(p.duration()).v, 0.0);
  }
  // Cruising case: 3 m at 1 m/s, 2 m/s^2: 0.5 s up, 2.5 s cruise, 0.5 s down.
  EXPECT_NEAR(TrapezoidalProfile(3.0, 1.0, 2.0).duration(), 3.5, 1e-12);
  // Triangle: 0.5 m: peak sqrt(0.5 * 2) = 1 exactly, duration 1 s.
  EXPECT_NEAR(TrapezoidalProfile(0.5, 5.0, 2.0).duration(), 1.0, 1e-12);
  EXPECT_THROW(TrapezoidalProfile(-1, 1, 1), std::invalid_argument);
  EXPECT_THROW(TrapezoidalProfile(1, 0, 1), std::invalid_argument);
}

TEST(TrapezoidalProfile, StretchedKeepsDistanceAndAcceleration) {
  const auto p = TrapezoidalProfile(1.0, 1.0, 2.0).stretched(4.0);
  EXPECT_NEAR(p.duration(), 4.0, 1e-12);
  EXPECT_NEAR(p.sample(4.0).s, 1.0, 1e-12);
  EXPECT_LT(p.peak_velocity(), 1.0);
  EXPECT_NEAR(p.sample(2.0).s, 0.5, 1e-9);  // symmetric
}

TEST(JointTrajectory, JointsFinishTogetherWithinTheirLimits) {
  JointVector q0 = JointVector::Zero(), q1, vmax, amax;
  q1 << 1.0, -0.2, 0.5, 0.0, 2.0, -1.0;
  vmax << 1, 1, 1, 2, 2, 2;
  amax << 2, 2, 2, 4, 4, 4;
  const JointTrajectory traj(q0, q1, vmax, amax);
  const double dt = 1e-3;
  JointVector prev_v = JointVector::Zero();
  for (double t = 0; t <= traj.duration(); t += dt) {
    const auto s = traj.sample(t);
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(s.velocity[j]), vmax[j] + 1e-9) << "joint " << j;
      EXPECT_LE(std::abs(s.velocity[j] - prev_v[j]) / dt, amax[j] + 1e-6) << "joint " << j;
    }
    prev_v = s.velocity;
  }
  EXPECT_TRUE(traj.sample(traj.duration()).position.isApprox(q1));
  // Synchronized: at mid-time every joint is half-way (symmetric profiles).
  const auto mid = traj.sample(0.5 * traj.duration());
  EXPECT_TRUE(mid.position.isApprox(0.5 * q1, 1e-9));
  vmax[3] = 0;
  EXPECT_THROW(JointTrajectory(q0, q1, vmax, amax), std::invalid_argument);
}

TEST(CartesianTrajectory, StraightLineWithinLinearAndAngularLimits) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(0.3, -0.1, 0.2);
  b.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const CartesianLimits lim{0.2, 0.5, 0.4, 1.0};
  const CartesianTrajectory traj(a, b, lim);
  const double dt = 1e-3;
  for (double t = 0; t <= traj.duration(); t += dt) {
    const auto s = traj.sample(t);
    EXPECT_LE(s.linear_velocity.norm(), lim.max_linear_velocity + 1e-9);
    EXPECT_LE(s.angular_velocity.norm(), lim.max_angular_velocity + 1e-9);
    // On the segment: the position minus start is parallel to the displacement.
    EXPECT_LT(s.pose.translation().cross(b.translation()).norm(), 1e-9);
  }
  EXPECT_TRUE(traj.sample(traj.duration()).pose.isApprox(b));
  // The rotation is the binding limit here: 1.2 rad at 0.4 rad/s, 1 rad/s^2 -> 3.4 s.
  EXPECT_NEAR(traj.duration(), 1.2 / 0.4 + 0.4 / 1.0, 1e-9);
}
