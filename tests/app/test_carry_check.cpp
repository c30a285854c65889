#include <gtest/gtest.h>

#include "app/carry_check.hpp"
#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/robot/cell_loader.hpp"

using namespace bimanip;
using effector::Arm;
using effector::JointVector;

namespace {
const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

JointVector joints(std::initializer_list<double> v) {
  JointVector q;
  std::copy(v.begin(), v.end(), q.data());
  return q;
}

// Campaign seed 48 (cube 5 mm / 3 degrees off), the carry before turn 3 as the MP asked for it:
// arm2 carries the cube away from arm1, which has just released it and stands at its way-out
// point. Sent as planned, arm2's wrist met arm1's jaw a second in (57 N, `unexpected_contact`).
agents::CarryQuery seed48_carry() {
  agents::CarryQuery q;
  q.carrier = Arm::A2;
  q.start = joints({0.23020190316180933, 0.46340791358854, -0.90083546230488498, 1.4225498407798753,
                    -0.55761604764806849, -1.6828171769229792});
  q.other = joints({0.28264906595356154, 0.43889600369092263, -0.95823939673775682,
                    1.5328283196278645, -0.58604213870141231, -1.630223645284647});
  q.via = {joints({0.23071608514828068, 0.51298907368130398, -1.0181406868454879,
                   1.4906017598732528, -0.55795952502050872, -1.6822017218945891}),
           joints({-0.43919514494891443, 0.45723471095318097, -0.4449046892144124,
                   -0.012330021738767015, 1.3945117575364481, 0}),
           joints({-0.43919514494891454, 0.4597199029076296, -0.40333114543491644,
                   -0.056388757472711548, 1.3945117575364487, 0})};
  Eigen::Matrix3d R;
  R << -M_SQRT1_2, M_SQRT1_2, 0, -M_SQRT1_2, -M_SQRT1_2, 0, 0, 0, 1;
  q.T_tool_cube.linear() = R;
  q.T_tool_cube.translation() = Eigen::Vector3d(0, 0, 0.0135);
  q.carrier_jaw_width_m = 0.0803;  // on the cube's edges
  q.other_jaw_width_m = 0.105;     // opened by the release
  return q;
}

// An independent check of what the arm will do: the blended trajectory at 1 ms, the scene as the
// query has it; the other arm's pairs only, or with `world` the table and the post too until the
// arm heads down to the placement (which brings the cube onto the post).
bool followed_path_clear(const agents::CarryQuery& q, const std::vector<JointVector>& via,
                         bool world = false) {
  sim::PlanningScene scene(model());
  scene.set_joint_positions(effector::other(q.carrier), q.other);
  scene.set_jaw_width(q.carrier, q.carrier_jaw_width_m);
  scene.set_jaw_width(effector::other(q.carrier), q.other_jaw_width_m);
  scene.attach_cube(q.carrier, q.T_tool_cube, world);
  std::vector<JointVector> points{q.start};
  points.insert(points.end(), via.begin(), via.end());
  const control::JointLimits l = control::scaled_joint_limits(model().arms[1], 1.0);
  const control::JointPathTrajectory traj(points, l.velocity, l.acceleration);
  for (double t = 0; t <= traj.duration(); t += 0.001) {
    scene.set_arms_only(!world || traj.heading_for(t) + 1 >= static_cast<int>(points.size()));
    if (!scene.collision_free(q.carrier, traj.sample(t).position)) return false;
  }
  return true;
}
}  // namespace

TEST(CarryCheck, ACarryThatWouldMeetTheOtherArmIsSentAroundIt) {
  planning::seed_planner_rng(48);
  const agents::CarryQuery q = seed48_carry();
  ASSERT_FALSE(followed_path_clear(q, q.via));  // the plan's carry, as the arm would follow it
  app::CarryCheck check(model());
  const agents::CarryPath p = check(q);
  EXPECT_TRUE(p.rerouted) << p.detail;
  EXPECT_NE(p.detail.find("meets"), std::string::npos) << p.detail;
  ASSERT_GE(p.via.size(), 2u);
  EXPECT_TRUE(p.via.back().isApprox(q.via.back()));  // put down where the plan puts it
  EXPECT_TRUE(followed_path_clear(q, p.via));
  EXPECT_TRUE(followed_path_clear(q, p.via, true));  // nor the table or the post on the way
  EXPECT_GT(check.planning_ms(), 0.0);
}

TEST(CarryCheck, AClearCarryIsSentAsPlanned) {
  agents::CarryQuery q = seed48_carry();
  q.other = JointVector::Zero();
  q.other[0] = 1.2;  // arm1 turned away from the cube
  ASSERT_TRUE(followed_path_clear(q, q.via));
  app::CarryCheck check(model());
  const agents::CarryPath p = check(q);
  EXPECT_FALSE(p.rerouted);
  EXPECT_TRUE(p.detail.empty()) << p.detail;
  EXPECT_EQ(p.via.size(), q.via.size());
  EXPECT_EQ(check.planning_ms(), 0.0);
}
