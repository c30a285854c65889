#include <gtest/gtest.h>

#include <cmath>

#include "bimanip/control/arm_controller.hpp"
#include "control_test_support.hpp"

using namespace bimanip;
using namespace bimanip::control;
using control::testing::arm1;
using control::testing::q_front;

namespace {
// Raw wrist reading of a contact force `f_base` acting at the tool point, plus the payload.
Wrench raw_reading(const robot::ArmKinematics& kin, const JointVector& q,
                   const Eigen::Vector3d& f_base, const Payload& payload) {
  const Eigen::Isometry3d T_bs = kin.T_base_flange(q) * kin.model().T_flange_sensor;
  const Eigen::Vector3d p_tool = kin.T_base_tool(q).translation();
  const Eigen::Vector3d g = Eigen::Vector3d(0, 0, -9.81) * payload.mass_kg;
  const Eigen::Vector3d com_base = T_bs * payload.com_sensor;
  Wrench w;
  w.force = T_bs.rotation().transpose() * (f_base + g);
  w.torque = T_bs.rotation().transpose() * ((p_tool - T_bs.translation()).cross(f_base) +
                                            (com_base - T_bs.translation()).cross(g));
  return w;
}
}  // namespace

TEST(WrenchCompensation, RemovesPayloadGravityInAnyOrientationAndBias) {
  const Payload payload{1.5, Eigen::Vector3d(0.01, 0.0, 0.1)};
  WrenchCompensator comp(payload);
  for (double angle : {0.0, 0.7, 2.0}) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    Wrench raw;
    raw.force = R.transpose() * Eigen::Vector3d(0, 0, -9.81 * 1.5);
    raw.torque = payload.com_sensor.cross(raw.force);
    const Wrench c = comp.compensate(raw, R);
    EXPECT_LT(c.force.norm(), 1e-9);
    EXPECT_LT(c.torque.norm(), 1e-9);
  }
  Wrench biased;
  biased.force = Eigen::Vector3d(1, -2, 0.5) + comp.gravity(Eigen::Matrix3d::Identity()).force;
  biased.torque = Eigen::Vector3d(0.1, 0, 0) + comp.gravity(Eigen::Matrix3d::Identity()).torque;
  comp.tare(biased, Eigen::Matrix3d::Identity());
  EXPECT_LT(comp.compensate(biased, Eigen::Matrix3d::Identity()).force.norm(), 1e-12);
  EXPECT_TRUE(comp.bias().force.isApprox(Eigen::Vector3d(1, -2, 0.5)));
}

TEST(WrenchCompensation, TransformMovesTheMomentPoint) {
  Wrench w;
  w.force = Eigen::Vector3d(0, 0, 10);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.1, 0, 0);
  const Wrench b = transform_wrench(w, T);
  // A 10 N z force through A's origin has, about a point 0.1 m along x, a moment of +1 N m about y.
  EXPECT_TRUE(b.torque.isApprox(Eigen::Vector3d(0, 1.0, 0)));
}

TEST(PositionForce, AdmittanceConvergesToTheForceSetPointAgainstASpring) {
  const auto& kin = arm1();
  const Payload payload{1.2, Eigen::Vector3d(0, 0, 0.12)};
  ArmControllerConfig cfg;
  cfg.payload = payload;
  ArmController ctl(kin, cfg);
  effector::ArmSensors s;
  s.joints.position = q_front();
  s.wrist = raw_reading(kin, s.joints.position, Eigen::Vector3d::Zero(), payload);
  ctl.reset(s);
  ctl.tare(s);
  AxisSettings axes = all_position();
  axes[2] = {AxisMode::Force, 10.0, 0.0, 400.0, 2.0};  // press 10 N along the approach axis
  const Eigen::Isometry3d T0 = kin.T_base_tool(s.joints.position);
  ctl.move_tool(T0, CartesianLimits{}, axes);
  // A wall 5 mm ahead of the tool along its approach axis, 5000 N/m; ideal joint servo.
  const Eigen::Vector3d n = T0.rotation().col(2);
  const Eigen::Vector3d p_wall = T0.translation() + 0.005 * n;
  const double k = 5000.0, dt = 0.002;
  double f_applied = 0;
  for (int i = 0; i < 2000; ++i) {
    const double pen = (kin.T_base_tool(s.joints.position).translation() - p_wall).dot(n);
    const Eigen::Vector3d f_contact =
        pen > 0 ? Eigen::Vector3d(-k * pen * n) : Eigen::Vector3d::Zero();
    s.wrist = raw_reading(kin, s.joints.position, f_contact, payload);
    const auto cmd = ctl.update(s, dt);
    s.joints.position = cmd.position;
    f_applied = k * std::max(0.0, pen);
  }
  EXPECT_NEAR(f_applied, 10.0, 0.2);
  EXPECT_NEAR(ctl.applied_wrench_tool().force.z(), 10.0, 0.2);
  // The position axes stayed put: no drift sideways.
  const Eigen::Vector3d d = kin.T_base_tool(s.joints.position).translation() - T0.translation();
  EXPECT_LT((d - d.dot(n) * n).norm(), 1e-4);
  EXPECT_NEAR(d.dot(n), 0.005 + 10.0 / k, 2e-4);
}

// The offsets are in the reference (task) frame; the reading comes in the tool frame, which a
// quarter turn under the torque set-point has turned by 90 deg about z. A force along the task's
// x must move the task's x offset, not y (the turner's compliance in the wrong frame).
TEST(PositionForce, RegulatesForceAlongTheTaskAxesAfterTheToolHasTurned) {
  PositionForceController pf(arm1());
  pf.reset(q_front());
  AxisSettings axes = all_position();
  axes[0] = axes[1] = {AxisMode::Force, 0.0, 1000.0, 400.0, 2.0};  // springs: e = -f / K
  axes[5] = {AxisMode::Force, 10 * M_PI / 2, 10.0, 4.0, 0.02};     // turns to 90 deg and stays
  pf.set_axes(axes);
  const Eigen::Vector3d f_task(5.0, 0.0, 0.0);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(pf.offset()[5], Eigen::Vector3d::UnitZ()).matrix();
    Wrench applied;
    applied.force = R.transpose() * f_task;  // the same task-frame force, seen by the tool
    pf.update(applied, 0.002);
  }
  EXPECT_NEAR(pf.offset()[5], M_PI / 2, 1e-3);
  EXPECT_NEAR(pf.offset()[0], -0.005, 1e-4);
  EXPECT_NEAR(pf.offset()[1], 0.0, 1e-4);
}

TEST(PositionForce, RejectsBadAxisSettingsNamingTheAxis) {
  PositionForceController pf(arm1());
  AxisSettings axes = all_position();
  axes[5] = {AxisMode::Force, 1.0, 0.0, 0.0, 1.0};
  try {
    pf.set_axes(axes);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rot_z"), std::string::npos);
  }
}

TEST(ArmController, CartesianMoveReachesTheGoalAndJointMoveTheJoints) {
  const auto& kin = arm1();
  ArmController ctl(kin);
  effector::ArmSensors s;
  s.joints.position = q_front();
  ctl.reset(s);
  Eigen::Isometry3d goal = kin.T_base_tool(s.joints.position);
  goal.translation() += Eigen::Vector3d(-0.05, 0.03, 0.02);
  ctl.move_tool(goal, CartesianLimits{});
  for (int i = 0; i < 1000 && !ctl.motion_done(); ++i)
    s.joints.position = ctl.update(s, 0.002).position;
  for (int i = 0; i < 50; ++i) s.joints.position = ctl.update(s, 0.002).position;
  EXPECT_TRUE(ctl.motion_done());
  EXPECT_LT((kin.T_base_tool(s.joints.position).translation() - goal.translation()).norm(), 1e-4);
  JointVector q_goal = s.joints.position;
  q_goal[5] += 0.3;
  ctl.move_joints(q_goal);
  for (int i = 0; i < 2000 && !ctl.motion_done(); ++i)
    s.joints.position = ctl.update(s, 0.002).position;
  EXPECT_TRUE(s.joints.position.isApprox(q_goal, 1e-9));
}

// The reading of a 1.4 kg gripper on a fast joint move, no contact: its weight and its m a. The
// controller removes both; gravity alone would leave m a, several newtons, as a false contact.
TEST(ArmController, APayloadsInertiaInAFastMoveIsNoContact) {
  const auto& kin = arm1();
  ArmControllerConfig cfg;
  cfg.payload = {1.4, Eigen::Vector3d(0, 0, 0.124)};
  ArmController ctl(kin, cfg);
  const JointVector q0 = q_front();
  JointVector goal = q0;
  goal[0] += 1.2;
  goal[1] -= 0.3;
  goal[4] += 0.8;
  const JointLimits l = scaled_joint_limits(kin.model(), 1.0);
  const JointTrajectory truth(q0, goal, l.velocity, l.acceleration);  // the same as the arm's
  const auto com = [&](double t) -> Eigen::Vector3d {
    const JointVector q = truth.sample(std::clamp(t, 0.0, truth.duration())).position;
    return kin.T_base_flange(q) * kin.model().T_flange_sensor * cfg.payload.com_sensor;
  };
  const auto reading = [&](double t) {
    constexpr double h = 1e-4;
    const Eigen::Vector3d a = (com(t + h) - 2 * com(t) + com(t - h)) / (h * h);
    const JointSample js = truth.sample(std::clamp(t, 0.0, truth.duration()));
    effector::ArmSensors s;
    s.joints.position = js.position;
    s.joints.velocity = js.velocity;
    const Eigen::Matrix3d R =
        (kin.T_base_flange(js.position) * kin.model().T_flange_sensor).rotation();
    const Eigen::Vector3d f = cfg.payload.mass_kg * (Eigen::Vector3d(0, 0, -9.81) - a);
    s.wrist.force = R.transpose() * f;
    s.wrist.torque = cfg.payload.com_sensor.cross(s.wrist.force);
    return std::pair{s, cfg.payload.mass_kg * a.norm()};
  };
  ctl.reset(reading(0).first);
  ctl.move_joints(goal);
  constexpr double kDt = 0.002;
  ctl.update(reading(0).first, kDt);
  double worst_inertia = 0, worst_read = 0, sum_inertia = 0, sum_read = 0;
  for (double t = kDt; t < truth.duration() - kDt; t += kDt) {
    const auto [s, inertia] = reading(t);
    ctl.update(s, kDt);
    const double read = ctl.applied_wrench_tool().force.norm();
    worst_inertia = std::max(worst_inertia, inertia);
    worst_read = std::max(worst_read, read);
    sum_inertia += inertia;
    sum_read += read;
  }
  EXPECT_GT(worst_inertia, 3.0);  // what gravity compensation alone would read as a contact
  // Where the profile switches its acceleration, one servo step reads the step's change.
  EXPECT_LT(worst_read, 0.5 * worst_inertia) << "inertia " << worst_inertia << " N";
  EXPECT_LT(sum_read, 0.02 * sum_inertia);
}

TEST(GripperController, RateLimitsTheWidthAndValidatesGoals) {
  robot::GripperModel model;
  GripperController g(model, 0.05);
  g.reset(0.09);
  g.close(30.0);
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.085, 1e-12);  // 5 cm/s for 0.1 s
  EXPECT_EQ(g.force_limit(), 30.0);
  for (int i = 0; i < 200; ++i) g.update(0.01);
  EXPECT_NEAR(g.width_command(), 0.0, 1e-12);  // past the closed end: the force limit squeezes
  EXPECT_TRUE(g.reference_settled());
  g.measure(0.054);  // the jaws closed on an object 54 mm wide
  g.open(0.06);      // opening starts from where the jaws are, not from the reference past them
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.059, 1e-12);
  g.close(30.0);
  for (int i = 0; i < 200; ++i) g.update(0.01);
  g.measure(0.02);  // nothing between the jaws: below the travel, opening starts from its end
  g.open(0.06);
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.058, 1e-12);
  EXPECT_THROW(g.open(0.2), std::invalid_argument);
  // Told the object's width, a close runs fast (0.15 m/s) down to it plus the margin, then gently.
  g.reset(0.09);
  g.close(30.0, 0.08);
  g.update(0.02);
  EXPECT_NEAR(g.width_command(), 0.087, 1e-12);
  for (int i = 0; i < 5; ++i) g.update(0.01);
  EXPECT_NEAR(g.width_command(), 0.0795, 1e-12);  // fast while above 0.08
  g.update(0.01);
  EXPECT_NEAR(g.width_command(), 0.079, 1e-12);  // then 5 cm/s
  EXPECT_THROW(GripperController(model, 0.05, 0.01), std::invalid_argument);
  EXPECT_THROW(g.close(500.0), std::invalid_argument);
  // Opening fast (letting go, or empty jaws) runs at 0.15 m/s all the way; the next plain opening
  // is gentle again.
  g.reset(0.06);
  g.open(0.08, true);
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.075, 1e-12);
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.08, 1e-12);
  g.open(0.07);
  g.update(0.1);
  EXPECT_NEAR(g.width_command(), 0.075, 1e-12);
}
