#include <gtest/gtest.h>

#include "app/transit_check.hpp"
#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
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
agents::TransitQuery seed48_carry() {
  agents::TransitQuery q;
  q.arm = Arm::A2;
  q.cube = agents::TransitQuery::Cube::Carried;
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
  q.jaw_width_m = 0.0803;       // on the cube's edges
  q.other_jaw_width_m = 0.105;  // opened by the release
  return q;
}

// An independent check of what the arm will do: the blended trajectory at 1 ms, the scene as the
// query has it; the other arm's pairs only, or with `world` the table and the post too until a
// carry heads down to the placement (which brings the cube onto the post).
bool followed_path_clear(const agents::TransitQuery& q, const std::vector<JointVector>& via,
                         bool world = false) {
  sim::PlanningScene scene(model());
  scene.set_joint_positions(effector::other(q.arm), q.other);
  scene.set_jaw_width(q.arm, q.jaw_width_m);
  scene.set_jaw_width(effector::other(q.arm), q.other_jaw_width_m);
  const bool carry = q.cube == agents::TransitQuery::Cube::Carried;
  if (carry)
    scene.attach_cube(q.arm, q.T_tool_cube, world);
  else
    scene.set_cube_pose(q.T_world_cube);
  std::vector<JointVector> points{q.start};
  points.insert(points.end(), via.begin(), via.end());
  const control::JointLimits l =
      control::scaled_joint_limits(model().arms[static_cast<std::size_t>(index(q.arm))], 1.0);
  const control::JointPathTrajectory traj(points, l.velocity, l.acceleration);
  const int descent = static_cast<int>(points.size()) - (carry ? 1 : 0);
  for (double t = 0; t <= traj.duration(); t += 0.001) {
    scene.set_arms_only(!world || traj.heading_for(t) >= descent);
    if (!scene.collision_free(q.arm, traj.sample(t).position)) return false;
  }
  return true;
}
}  // namespace

TEST(TransitCheck, ACarryThatWouldMeetTheOtherArmIsSentAroundIt) {
  planning::seed_planner_rng(48);
  const agents::TransitQuery q = seed48_carry();
  ASSERT_FALSE(followed_path_clear(q, q.via));  // the plan's carry, as the arm would follow it
  app::TransitCheck check(model());
  const agents::TransitPath p = check(q);
  EXPECT_TRUE(p.rerouted) << p.detail;
  EXPECT_NE(p.detail.find("meets"), std::string::npos) << p.detail;
  ASSERT_GE(p.via.size(), 2u);
  EXPECT_TRUE(p.via.back().isApprox(q.via.back()));  // put down where the plan puts it
  EXPECT_TRUE(followed_path_clear(q, p.via));
  EXPECT_TRUE(followed_path_clear(q, p.via, true));  // nor the table or the post on the way
  EXPECT_GT(check.planning_ms(), 0.0);
}

TEST(TransitCheck, AClearCarryIsSentAsPlanned) {
  agents::TransitQuery q = seed48_carry();
  q.other = JointVector::Zero();
  q.other[0] = 1.2;  // arm1 turned away from the cube
  ASSERT_TRUE(followed_path_clear(q, q.via));
  app::TransitCheck check(model());
  const agents::TransitPath p = check(q);
  EXPECT_FALSE(p.rerouted);
  EXPECT_TRUE(p.detail.empty()) << p.detail;
  EXPECT_EQ(p.via.size(), q.via.size());
  EXPECT_EQ(check.planning_ms(), 0.0);
}

// A Reach's route from one side of the cube standing on its post to the other, at its height: the
// straight joint path sweeps the jaws through the cube, so the route goes around it.
TEST(TransitCheck, ARouteThroughTheStandingCubeGoesAroundIt) {
  planning::seed_planner_rng(7);
  const robot::CellModel& m = model();
  const robot::ArmKinematics kin(m.arms[0]);
  const auto tool_beside_cube = [&](double y) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // approach along the world's x
    T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    T.translation() = m.T_world_cube_home.translation() + Eigen::Vector3d(-0.02, y, 0);
    return kin.inverse_nearest(m.T_world_base[0].inverse() * T, JointVector::Zero());
  };
  const auto a = tool_beside_cube(-0.12), b = tool_beside_cube(0.12);
  ASSERT_TRUE(a && b);
  agents::TransitQuery q;
  q.arm = Arm::A1;
  q.start = *a;
  q.via = {*b};
  q.other = JointVector::Zero();
  q.other[0] = 1.2;  // arm2 turned away
  q.jaw_width_m = q.other_jaw_width_m = 0.105;
  q.cube = agents::TransitQuery::Cube::Standing;
  q.T_world_cube = m.T_world_cube_home;
  app::TransitCheck check(m);
  const agents::TransitPath p = check(q);
  EXPECT_TRUE(p.rerouted) << p.detail;
  EXPECT_NE(p.detail.find("cube_"), std::string::npos) << p.detail;
  ASSERT_FALSE(p.via.empty());
  EXPECT_TRUE(p.via.back().isApprox(*b));
  EXPECT_FALSE(followed_path_clear(q, q.via, true));  // the plan's route, as followed
  EXPECT_TRUE(followed_path_clear(q, p.via, true));   // clear of the cube, post, table and arm2
}
