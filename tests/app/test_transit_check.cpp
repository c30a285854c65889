#include <gtest/gtest.h>

#include <algorithm>

#include "app/transit_check.hpp"
#include "bimanip/agents/lock_step.hpp"
#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/task/plan_request.hpp"
#include "bimanip/task/via_points.hpp"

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
// placing carry heads down to the placement (which brings the cube onto the post).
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
  const bool placing = carry && q.placing;
  control::JointPathOptions options;
  options.exact_last_segment = placing;
  const control::JointPathTrajectory traj(points, l.velocity, l.acceleration, options);
  const int descent = static_cast<int>(points.size()) - (placing ? 1 : 0);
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

// Between mid-air placements a carry has no descent: checked against the whole scene to its end,
// and rerouted to its end.
TEST(TransitCheck, ACarryBetweenMidAirPlacementsIsCheckedAndReroutedToItsEnd) {
  planning::seed_planner_rng(48);
  agents::TransitQuery q = seed48_carry();
  q.placing = false;
  ASSERT_FALSE(followed_path_clear(q, q.via));
  app::TransitCheck check(model());
  const agents::TransitPath p = check(q);
  EXPECT_TRUE(p.rerouted) << p.detail;
  ASSERT_GE(p.via.size(), 1u);
  EXPECT_TRUE(p.via.back().isApprox(q.via.back()));
  // Its last point is the RRT's goal: no plan's point before it is kept for a descent.
  EXPECT_TRUE(std::none_of(p.via.begin(), p.via.end() - 1, [&](const JointVector& x) {
    return x.isApprox(q.via[q.via.size() - 2]);
  }));
  EXPECT_TRUE(followed_path_clear(q, p.via, true));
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

namespace {

// The plan of `moves` for the cell's cube, unrotated at home, with its via-points as a run has
// them.
task::PlanResult plan_of(const char* moves) {
  task::PlannerConfig planner = task::load_planner_config(task::default_planner_config_path());
  planner.start_orientation = 0;
  const task::PlannerSetup setup(model(), planner);
  cube::TwoPhaseSolver solver;
  task::PlanRequest request;
  request.moves = cube::to_face_turns(cube::parse_moves(moves));
  task::PlanResult r = task::make_plan(setup, solver, request);
  if (r.plan.feasible) task::add_via_points(model(), r.steps);
  return r;
}

// A 4 cm box on the first routed Reach, `at` of the way from the arm's zero pose (where the run
// starts) to the route's first point (1: on it): the plan, which never saw the box, sends the arm
// through it.
sim::ObstacleBox box_on_a_route(const std::vector<task::SkillStep>& steps, double at) {
  for (const task::SkillStep& s : steps) {
    if (s.skill != task::SkillKind::Reach || s.via.empty()) continue;
    const robot::ArmKinematics kin(model().arms[index(s.arm)]);
    const auto tool = [&](const JointVector& q) -> Eigen::Vector3d {
      return (model().T_world_base[index(s.arm)] * kin.T_base_tool(q)).translation();
    };
    const JointVector mid = at * s.via.front();
    return {"obstacle0", Eigen::Isometry3d(Eigen::Translation3d(tool(mid))),
            Eigen::Vector3d::Constant(0.02)};
  }
  ADD_FAILURE() << "no routed Reach";
  return {"obstacle0", Eigen::Isometry3d::Identity(), Eigen::Vector3d::Constant(0.02)};
}

struct BoxRun {
  bool success = false;
  std::string failed_check;  // the guard or check a failed run ended on
  std::string failure;       // in words
  int reaches_rerouted = 0;
  int routes_during_carry = 0;
  int samples_in_box = 0;     // of the arms' joints every 10 ms, by an independent scene
  int samples_arms_near = 0;  // the two arms within 1 mm of each other (or an arm of itself)
  int samples = 0;
  double end_s = 0;  // sim time at the plan's end
};

// The plan executed on the MuJoCo cell with the box in it (the cube and the jaws collide with it;
// the arms' links, which collide with nothing in the simulation, are checked against it here).
BoxRun run_with_box(const task::PlanResult& plan, const std::optional<sim::ObstacleBox>& box,
                    bool checked, bool during_carry = true) {
  sim::SimConfig config;
  if (box) config.obstacles = {*box};
  sim::SimCell cell(model(), config);
  skill::library::CellIo io(cell, model());
  io.initialize();
  app::TransitCheck check(model(), config.obstacles);
  agents::PlanExecutionOptions options;
  options.reach_during_carry = during_carry;
  if (checked)
    options.transit_checker = [&check](const agents::TransitQuery& q) { return check(q); };
  agents::PlanExecution execution(io, plan.steps, options);
  agents::LockStep system(io, execution, {10, 120.0});
  std::vector<std::array<JointVector, 2>> qs;
  int step = 0;
  system.edp().set_sampler([&](const effector::CellHardware& hw) {
    execution.sample(hw);
    if (step++ % 5 == 0)
      qs.push_back({hw.read(Arm::A1).joints.position, hw.read(Arm::A2).joints.position});
  });
  BoxRun out;
  const agents::MpResult& r = system.run();
  out.success = r.success;
  if (r.failure) out.failed_check = r.failure->guard;
  if (r.failure) out.failure = r.failure->to_string();
  out.reaches_rerouted = execution.reaches_rerouted();
  out.routes_during_carry = execution.routes_during_carry();
  out.end_s = cell.time_s();
  sim::PlanningScene scene(model(), {.boxes = config.obstacles});
  scene.set_cube_pose(Eigen::Isometry3d(Eigen::Translation3d(0, 0, -5)));  // the arms' pairs only
  scene.set_arms_only(true);
  for (const auto& q : qs) {
    bool in_box = false, near = false;
    for (const Arm a : {Arm::A1, Arm::A2}) {
      scene.set_joint_positions(effector::other(a), q[index(effector::other(a))]);
      const auto c = scene.collision(a, q[index(a)], -0.004);  // closer than 1 mm
      const bool with_box = c && box && (c->a == box->name || c->b == box->name);
      in_box = in_box || with_box;
      near = near || (c && !with_box);  // the table, the post and the cube are left out
    }
    out.samples_in_box += in_box ? 1 : 0;
    out.samples_arms_near += near ? 1 : 0;
  }
  out.samples = static_cast<int>(qs.size());
  return out;
}

}  // namespace

// Issue 16's obstacle: a box in the cell on a route the plan chose without it. The run's transit
// check sends that Reach around it, and an independent check of the arms' joints every 10 ms finds
// them never within 1 mm of it (0 of 1612 samples); with the check off, the same plan drives an
// arm through it (32 of 1618 samples) and, the links colliding with nothing in the simulation,
// nothing else would tell.
TEST(TransitCheck, ARunGoesAroundAnObstacleBoxOnItsRoute) {
  const task::PlanResult plan = plan_of("R");
  ASSERT_TRUE(plan.plan.feasible) << plan.plan.reason;
  const sim::ObstacleBox box = box_on_a_route(plan.steps, 0.5);
  const BoxRun checked = run_with_box(plan, box, true);
  EXPECT_TRUE(checked.success) << checked.failure;
  EXPECT_GE(checked.reaches_rerouted, 1);
  EXPECT_EQ(checked.samples_in_box, 0) << "of " << checked.samples;
  const BoxRun unchecked = run_with_box(plan, box, false);
  EXPECT_GT(unchecked.samples_in_box, 0) << "the box is not on the planned route";
}

// A box where the route must go (its first point, the pre-approach pose): no way around it, so the
// transit is never sent and the run ends there, naming it; the arm never came near the box.
TEST(TransitCheck, ARouteIntoABoxIsNeverSent) {
  planning::seed_planner_rng(1);  // any reroute on the way reproduced
  const task::PlanResult plan = plan_of("R");
  ASSERT_TRUE(plan.plan.feasible) << plan.plan.reason;
  const BoxRun blocked = run_with_box(plan, box_on_a_route(plan.steps, 1.0), true);
  EXPECT_FALSE(blocked.success);
  EXPECT_EQ(blocked.failed_check, "collision_free_path");
  EXPECT_EQ(blocked.samples_in_box, 0);
}

namespace {
// Seed 48's carry by arm2 with arm1 moving at the same time from where it stood, along `route`.
agents::TransitQuery arm1_during_seed48_carry(const std::vector<JointVector>& route) {
  const agents::TransitQuery carry = seed48_carry();
  agents::TransitQuery q = carry;
  q.arm = Arm::A1;
  q.start = carry.other;
  q.via = route;
  q.other = carry.start;
  q.other_via = carry.via;
  q.jaw_width_m = carry.other_jaw_width_m;
  q.other_jaw_width_m = carry.jaw_width_m;
  q.cube = agents::TransitQuery::Cube::HeldByOther;  // in arm2's hand, moving with it
  return q;
}

// An independent check of two arms moving at once: both blended trajectories at 1 ms, arm1's
// running `lag_s` behind arm2's (negative: ahead), each standing at its end once there; the arms'
// and the carried cube's pairs.
bool followed_together_clear(const agents::TransitQuery& q, double lag_s) {
  sim::PlanningScene scene(model());
  scene.set_jaw_width(q.arm, q.jaw_width_m);
  scene.set_jaw_width(effector::other(q.arm), q.other_jaw_width_m);
  scene.attach_cube(effector::other(q.arm), q.T_tool_cube);
  scene.set_arms_only(true);
  const auto timed = [](Arm a, const JointVector& start, const std::vector<JointVector>& via) {
    std::vector<JointVector> points{start};
    points.insert(points.end(), via.begin(), via.end());
    const control::JointLimits l =
        control::scaled_joint_limits(model().arms[static_cast<std::size_t>(index(a))], 1.0);
    return control::JointPathTrajectory(points, l.velocity, l.acceleration);
  };
  const auto mine = timed(q.arm, q.start, q.via);
  const auto theirs = timed(effector::other(q.arm), q.other, q.other_via);
  const double end = std::max(mine.duration() + lag_s, theirs.duration()) + 0.001;
  for (double t = 0; t <= end; t += 0.001) {
    scene.set_joint_positions(effector::other(q.arm), theirs.sample(t).position);
    if (!scene.collision_free(q.arm, mine.sample(std::max(0.0, t - lag_s)).position)) return false;
  }
  return true;
}
}  // namespace

// Arm1 standing where seed 48 had it: arm2's carry comes through it, so arm1's route (a small
// motion there) is not run with the carry.
TEST(TransitCheck, ARouteInTheCarrysWayIsNotRunWithIt) {
  JointVector stay = seed48_carry().other;
  stay[5] += 0.05;
  const agents::TransitQuery q = arm1_during_seed48_carry({stay});
  ASSERT_FALSE(followed_together_clear(q, 0.0));
  app::TransitCheck check(model());
  const agents::TransitPath p = check(q);
  EXPECT_TRUE(p.blocked);
  EXPECT_FALSE(p.rerouted);
  EXPECT_NE(p.detail.find("into the carry"), std::string::npos) << p.detail;
}

// Arm1 leaving that place at once: standing, arm2 would meet it a second into the carry, but
// arm1 is gone by then. Run together, the two paths keep clear with arm1 up to 0.1 s late or
// early, as an independent check at 1 ms finds.
TEST(TransitCheck, ARouteThatLeavesTheCarrysWayInTimeRunsWithIt) {
  JointVector away = seed48_carry().other;
  away[0] += 1.0;  // the base turned away from the cube
  away[1] -= 0.3;
  const agents::TransitQuery q = arm1_during_seed48_carry({away});
  app::TransitCheck check(model());
  const agents::TransitPath p = check(q);
  EXPECT_FALSE(p.blocked) << p.detail;
  for (const double lag : {-0.1, -0.05, 0.0, 0.05, 0.1})
    EXPECT_TRUE(followed_together_clear(q, lag)) << "arm1 " << lag << " s late";
  // Standing still instead, or leaving 1.2 s late, arm1 would be met.
  const agents::TransitQuery standing = seed48_carry();
  EXPECT_FALSE(followed_path_clear(standing, standing.via));
  EXPECT_FALSE(followed_together_clear(q, 1.2));
}

// Issue 17: the plan of "R U" has the free arm reach during the carry. The MP runs that route with
// the carry (the two timed paths checked together), and the plan ends sooner than with the route
// after the carry; an independent check of both arms' joints every 10 ms finds them never within
// 1 mm of each other.
TEST(TransitCheck, ARouteRunsDuringTheCarryAndTheArmsKeepApart) {
  // Seeded: a carry RRT-Connect reroutes keeps the other arm standing, and the clock-seeded
  // sampling rerouted the one carry with a route in some runs.
  planning::seed_planner_rng(11);
  const task::PlanResult plan = plan_of("R U");
  ASSERT_TRUE(plan.plan.feasible) << plan.plan.reason;
  const BoxRun together = run_with_box(plan, std::nullopt, true);
  EXPECT_TRUE(together.success) << together.failure;
  EXPECT_GE(together.routes_during_carry, 1);
  EXPECT_EQ(together.samples_arms_near, 0) << "of " << together.samples;
  const BoxRun after = run_with_box(plan, std::nullopt, true, false);
  EXPECT_TRUE(after.success) << after.failure;
  EXPECT_EQ(after.routes_during_carry, 0);
  EXPECT_LT(together.end_s, after.end_s - 0.5);
  std::printf("plan of R U: %.2f s with %d route(s) during the carry, %.2f s after it\n",
              together.end_s, together.routes_during_carry, after.end_s);
}
