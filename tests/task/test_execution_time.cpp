// The executed plan's estimate: motions timed through their via-points from where each arm stands,
// the skills' other parts at their measured times.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/execution_time.hpp"

namespace bimanip::task {
namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

JointVector q(double a, double b) {
  JointVector v = JointVector::Zero();
  v << a, b, -a, 0.5 * b, 0.0, a;
  return v;
}

// `placing`: a carry's path onto a support, which comes straight down its last segment.
double path_s(effector::Arm arm, const std::vector<JointVector>& points, bool placing = false) {
  const control::JointLimits l = control::scaled_joint_limits(model().arms[index(arm)], 1.0);
  control::JointPathOptions options;
  options.exact_last_segment = placing;
  return control::JointPathTrajectory(points, l.velocity, l.acceleration, options).duration();
}

SkillStep step(SkillKind kind, effector::Arm arm, const JointVector& target,
               std::vector<JointVector> via = {}) {
  SkillStep s;
  s.skill = kind;
  s.arm = arm;
  s.q_target = target;
  s.via = std::move(via);
  s.supported = kind == SkillKind::Transfer;  // a carry onto the post unless a test says not
  return s;
}

TEST(ExecutionTime, MotionsStartWhereEachArmsLastStepLeftIt) {
  using effector::Arm;
  const effector::PerArm<JointVector> start{q(0, 0), q(0.1, 0.1)};
  const JointVector g1 = q(0.5, 0.2), far = q(0.3, 0.6), g2 = q(0.4, -0.2);
  const std::vector<SkillStep> steps{
      step(SkillKind::Reach, Arm::A1, g1, {q(0.2, 0.1), q(0.45, 0.2)}),
      step(SkillKind::Grasp, Arm::A1, g1),
      step(SkillKind::Turn, Arm::A1, q(0.5, 0.2)),
      step(SkillKind::Release, Arm::A1, g1, {far}),
      step(SkillKind::Transfer, Arm::A2, g2, {q(0.2, 0.0), g2}),
  };
  ExecutionTimes t;
  const ExecutionEstimate e = estimate_execution(model().arms, steps, start, t);
  const double reach = path_s(Arm::A1, {start[Arm::A1], q(0.2, 0.1), q(0.45, 0.2)}) + t.reach_s;
  const double release = t.release_s + path_s(Arm::A1, {g1, far});  // from where it opens
  const double carry = path_s(Arm::A2, {start[Arm::A2], q(0.2, 0.0), g2}, true) + t.transfer_s;
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Reach), reach, 1e-9);
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Grasp), t.grasp_s, 1e-9);
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Turn), t.turn_s, 1e-9);
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Release), release, 1e-9);
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Transfer), carry, 1e-9);
  EXPECT_NEAR(e.total_s, reach + t.grasp_s + t.turn_s + release + carry, 1e-9);
  // Half the joints' speed and acceleration: the motion takes 1.4 to 2 times as long (sqrt 2
  // for motions that never cruise), the skill's other parts no longer.
  t.joint_speed_scale = 0.5;
  const double slow =
      estimate_execution(model().arms, steps, start, t).by_skill_s.at(SkillKind::Reach) - t.reach_s;
  EXPECT_GE(slow, 1.41 * (reach - t.reach_s));
  EXPECT_LE(slow, 2.0 * (reach - t.reach_s) + 1e-9);
}

// A carry between mid-air placements has no descent: it blends into its last segment, where one
// onto a support stops at the corner first.
TEST(ExecutionTime, ACarryOntoASupportStopsBeforeItsDescentAndOneInMidAirDoesNot) {
  using effector::Arm;
  const effector::PerArm<JointVector> start{q(0, 0), q(0.1, 0.1)};
  const JointVector g2 = q(0.4, -0.2);
  SkillStep carry = step(SkillKind::Transfer, Arm::A2, g2, {q(0.3, 0.0), g2});
  const ExecutionTimes t;
  const std::vector<JointVector> points{start[Arm::A2], q(0.3, 0.0), g2};
  const double placing = estimate_execution(model().arms, {carry}, start, t).total_s;
  EXPECT_NEAR(placing, path_s(Arm::A2, points, true) + t.transfer_s, 1e-9);
  carry.supported = false;
  const double mid_air = estimate_execution(model().arms, {carry}, start, t).total_s;
  EXPECT_NEAR(mid_air, path_s(Arm::A2, points, false) + t.transfer_s, 1e-9);
  EXPECT_LT(mid_air, placing - 0.05);
}

// The other arm's Reach right after a carry runs its route during it: only the route's part that
// outlasts the carry adds to the time; its other parts (look, approach) follow the carry.
TEST(ExecutionTime, AReachRouteRightAfterACarryRunsDuringIt) {
  using effector::Arm;
  const effector::PerArm<JointVector> start{q(0, 0), q(0.1, 0.1)};
  const JointVector g2 = q(0.4, -0.2), g1 = q(0.5, 0.2);
  const auto plan = [&](const JointVector& short_or_long) {
    return std::vector<SkillStep>{
        step(SkillKind::Transfer, Arm::A2, g2, {q(-0.6, -0.4), g2}),
        step(SkillKind::Reach, Arm::A1, g1, {short_or_long, g1}),
    };
  };
  const ExecutionTimes t;
  const double carry = path_s(Arm::A2, {start[Arm::A2], q(-0.6, -0.4), g2}, true) + t.transfer_s;
  // A route longer than the carry: its excess counts.
  const JointVector far = q(-1.5, 0.9);
  const double route = path_s(Arm::A1, {start[Arm::A1], far, g1});
  ASSERT_GT(route, carry);
  const ExecutionEstimate e = estimate_execution(model().arms, plan(far), start, t);
  EXPECT_NEAR(e.by_skill_s.at(SkillKind::Reach), route - carry + t.reach_s, 1e-9);
  EXPECT_NEAR(e.total_s, route + t.reach_s, 1e-9);
  // A route within the carry adds nothing but the Reach's other parts.
  const JointVector near = q(0.45, 0.2);
  ASSERT_LT(path_s(Arm::A1, {start[Arm::A1], near, g1}), carry);
  EXPECT_NEAR(estimate_execution(model().arms, plan(near), start, t).total_s, carry + t.reach_s,
              1e-9);
  // Not run together (no transit checker in the MP): one after the other.
  ExecutionTimes serial = t;
  serial.routes_during_carry = false;
  EXPECT_NEAR(estimate_execution(model().arms, plan(far), start, serial).total_s,
              carry + route + t.reach_s, 1e-9);
}

// A turn on the post about a horizontal axis is made with the cube lifted off it and set down
// after: that adds post_lift_s; about the vertical, or in mid-air, it does not.
TEST(ExecutionTime, ATurnOnThePostAboutAHorizontalAxisAddsTheLift) {
  using effector::Arm;
  const effector::PerArm<JointVector> start{q(0, 0), q(0.1, 0.1)};
  SkillStep turn = step(SkillKind::Turn, Arm::A1, start[Arm::A1]);
  turn.angle_rad = M_PI / 2;
  turn.axis_world = Eigen::Vector3d::UnitX();
  ExecutionTimes t;
  const auto time = [&] { return estimate_execution(model().arms, {turn}, start, t).total_s; };
  EXPECT_NEAR(time(), t.turn_s, 1e-9);  // in mid-air
  turn.supported = true;
  EXPECT_TRUE(lifts_off_support(turn));
  EXPECT_NEAR(time(), t.turn_s + t.post_lift_s, 1e-9);
  turn.axis_world = Eigen::Vector3d(0.1, 0, -1);  // about the vertical: the layer sweeps no support
  EXPECT_FALSE(lifts_off_support(turn));
  EXPECT_NEAR(time(), t.turn_s, 1e-9);
  turn.axis_world = Eigen::Vector3d::UnitY();
  t.post_lift_s = 0.0;  // a run that turns where the cube stands
  EXPECT_NEAR(time(), t.turn_s, 1e-9);
}

TEST(ExecutionTime, BadTimesAreNamedByKey) {
  EXPECT_EQ(load_execution_times(YAML::Load("{reach_s: 4.5}")).reach_s, 4.5);
  try {
    (void)load_execution_times(YAML::Load("{reach: 1}"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "planner.execution_times.reach: unknown key");
  }
  EXPECT_THROW((void)load_execution_times(YAML::Load("{grasp_s: -1}")), std::invalid_argument);
  try {
    (void)load_execution_times(YAML::Load("{post_lift_s: -1.66}"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("post_lift_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)load_execution_times(YAML::Load("{joint_speed_scale: 2}")),
               std::invalid_argument);
  EXPECT_THROW((void)load_execution_times(YAML::Load("{turn_s: fast}")), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::task
