// The visual servo's control law (control::PoseServo): exponential decrease of the pose error,
// the Cartesian limits kept when the goal jumps.
#include <gtest/gtest.h>

#include <cmath>

#include "bimanip/control/pose_servo.hpp"

namespace bimanip::control {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

// Small errors stay within the limits: the error falls by e^-gain per second, in translation and
// in theta-u alike, and the servo comes to rest on the goal.
TEST(PoseServo, SmallErrorsDecreaseExponentially) {
  PoseServoGains g;
  g.gain_per_s = 4.0;
  g.limits = {1.0, 100.0, 10.0, 1000.0};  // out of the way
  PoseServo s(pose({0, 0, 0}, 0), g);
  s.set_goal(pose({0.004, -0.003, 0.0}, 0.02));
  const double e0 = s.error_m(), r0 = s.error_rad();
  const double dt = 0.002;
  for (int i = 0; i < 250; ++i) (void)s.step(dt);  // 0.5 s
  EXPECT_NEAR(s.error_m() / e0, std::exp(-4.0 * 0.5), 0.01);
  EXPECT_NEAR(s.error_rad() / r0, std::exp(-4.0 * 0.5), 0.01);
  for (int i = 0; i < 2000; ++i) (void)s.step(dt);
  EXPECT_LT(s.error_m(), 1e-6);
  EXPECT_LT(s.speed_mps(), 1e-5);
}

// A goal 10 cm away: the speed never passes its limit, nor changes faster than the acceleration
// limit, even when the goal jumps by 5 cm halfway.
TEST(PoseServo, KeepsTheCartesianLimitsWhenTheGoalJumps) {
  PoseServoGains g;
  g.gain_per_s = 4.0;
  g.limits = {0.1, 0.5, 0.5, 2.0};
  PoseServo s(pose({0, 0, 0}, 0), g);
  s.set_goal(pose({0.1, 0, 0}, 0.3));
  const double dt = 0.002;
  Eigen::Vector3d v_last = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2000; ++i) {
    if (i == 300) s.set_goal(pose({0.1, 0.05, 0}, -0.2));
    const CartesianSample c = s.step(dt);
    EXPECT_LE(c.linear_velocity.norm(), g.limits.max_linear_velocity + 1e-12);
    EXPECT_LE(c.angular_velocity.norm(), g.limits.max_angular_velocity + 1e-12);
    EXPECT_LE((c.linear_velocity - v_last).norm(), g.limits.max_linear_acceleration * dt + 1e-12);
    v_last = c.linear_velocity;
  }
  EXPECT_LT(s.error_m(), 1e-4);
  EXPECT_LT(s.error_rad(), 1e-3);
}

}  // namespace
}  // namespace bimanip::control
