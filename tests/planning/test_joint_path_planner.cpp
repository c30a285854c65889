// Motion planning in the cell's planning scene (the MuJoCo model of the cell as modelled, both
// arms, the table, the post and the cube). The straight line when it is free; RRT-Connect around a
// cube in its way; every returned path free under the dense 1 mm / 0.5 degree re-check;
// impossible requests named.
#include <gtest/gtest.h>

#include "bimanip/planning/joint_path_planner.hpp"
#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::planning {
namespace {

using effector::Arm;
using effector::JointVector;

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

// arm1's two viewing poses of the cube: above and below it, 0.3 and 0.25 m away.
JointVector above() { return *robot::default_cube_view_joints(model(), Arm::A1); }
JointVector below() { return *robot::low_cube_view_joints(model(), Arm::A1); }

TEST(JointPathPlanner, TakesTheStraightLineWhenItIsFree) {
  sim::PlanningScene scene(model());
  JointPathPlanner planner(scene);
  JointVector rolled = above();
  rolled[5] += 0.5;  // the wrist rolls in place
  const PathResult r = planner.plan({Arm::A1, above(), rolled});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.path.size(), 2U);
}

TEST(JointPathPlanner, GoesAroundTheCubeAndThePathPassesTheDenseCheck) {
  seed_planner_rng(7);
  // From above the cube to below it the straight joint line sweeps the jaws through the cube:
  // the planner must find a way around, which the dense check confirms.
  sim::PlanningScene scene(model());
  JointPathPlanner planner(scene);
  ASSERT_TRUE(first_collision(scene, Arm::A1, {above(), below()}, 0.001, 0.5 * M_PI / 180))
      << "the straight line is free: the test needs one that is not";
  const PathResult r = planner.plan({Arm::A1, above(), below()});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_FALSE(r.direct);
  EXPECT_GE(r.path.size(), 3U);
  EXPECT_EQ(r.path.front(), above());
  EXPECT_EQ(r.path.back(), below());
  EXPECT_FALSE(first_collision(scene, Arm::A1, r.path, 0.001, 0.5 * M_PI / 180));
}

TEST(JointPathPlanner, NamesAStartInCollisionAndAGoalOutOfLimits) {
  sim::PlanningScene scene(model());
  JointPathPlanner planner(scene);
  JointVector down = JointVector::Zero();
  down[1] = 40 * M_PI / 180;
  down[2] = 85 * M_PI / 180;
  PathResult r = planner.plan({Arm::A1, down, above()});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("start in collision: "), std::string::npos) << r.failure;
  JointVector far = above();
  far[1] = 1.2;  // joint2's limit is 40 degrees
  r = planner.plan({Arm::A1, above(), far});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("goal: joint2 at 68.8 deg is outside its limits"), std::string::npos)
      << r.failure;
}

TEST(JointPathPlanner, NoPathWithinTheBudgetIsNamed) {
  // Above the cube to below it needs a way around (see above); the straight line's checks spend a
  // budget of one check before RRT-Connect starts, and 1 us is gone as soon. (With 100, the line
  // left RRT-Connect some 90, in which its sampling, seeded by the clock here, once found a way:
  // the AddressSanitizer job, 2026-12-25.)
  sim::PlanningScene scene(model());
  JointPathPlanner planner(scene);
  PathResult r = planner.plan({Arm::A1, above(), below(), 1});
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.failure.find("no collision-free path found in 1 collision checks"), std::string::npos)
      << r.failure;
  r = planner.plan({Arm::A1, above(), below(), PathRequest{}.max_checks, 1e-6});
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("no collision-free path found in 0.00 s"), std::string::npos)
      << r.failure;
}

}  // namespace
}  // namespace bimanip::planning
