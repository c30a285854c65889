// The planning scene: MuJoCo's collision detection on the cell as modelled. Free where the arms
// are clear, a collision named where a link is in the table, the cube, the other arm or a box.
#include <gtest/gtest.h>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/planning_scene.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;
using effector::JointVector;

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

JointVector above() { return *robot::default_cube_view_joints(model(), Arm::A1); }

TEST(PlanningScene, TheHomePosesAreFreeAndAnArmInTheTableIsNot) {
  PlanningScene scene(model());
  EXPECT_TRUE(scene.collision_free(Arm::A1, JointVector::Zero()));
  EXPECT_TRUE(scene.collision_free(Arm::A2, JointVector::Zero()));
  EXPECT_TRUE(scene.collision_free(Arm::A1, above()));
  JointVector down = JointVector::Zero();
  down[1] = 40 * M_PI / 180;  // shoulder forward, elbow down: the gripper in the table
  down[2] = 85 * M_PI / 180;
  const auto c = scene.collision(Arm::A1, down);
  ASSERT_TRUE(c.has_value());
  EXPECT_NE((c->a + c->b).find("arm1"), std::string::npos) << c->a << " / " << c->b;
  EXPECT_GT(scene.allowed_pairs(), 0);
}

TEST(PlanningScene, TheOtherArmIsAnObstacleWhereItWasSet) {
  PlanningScene scene(model());
  // arm2 at arm1's viewing pose, mirrored: both jaws near the cube from either side are free...
  scene.set_joint_positions(Arm::A2, *robot::default_cube_view_joints(model(), Arm::A2));
  EXPECT_TRUE(scene.collision_free(Arm::A1, above()));
  // ...but arm1's tool at the cube's centre is in the cube.
  const robot::ArmKinematics kin(model().arms[0]);
  Eigen::Isometry3d T = model().T_world_base[0].inverse() * model().T_world_cube_home;
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto q = kin.inverse_nearest(T, JointVector::Zero());
  ASSERT_TRUE(q.has_value());
  EXPECT_FALSE(scene.collision_free(Arm::A1, *q));
}

TEST(PlanningScene, AnAttachedCubeMovesWithItsHolderWhoseJawsMayTouchIt) {
  // Each arm's tool at the cube's centre on its post, approaching it along the base's y.
  const auto tool_at_cube = [](Arm arm) {
    const auto i = static_cast<std::size_t>(index(arm));
    Eigen::Isometry3d T = model().T_world_base[i].inverse() * model().T_world_cube_home;
    T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return robot::ArmKinematics(model().arms[i]).inverse_nearest(T, JointVector::Zero());
  };
  const auto q1 = tool_at_cube(Arm::A1), q2 = tool_at_cube(Arm::A2);
  ASSERT_TRUE(q1 && q2);
  PlanningScene scene(model());
  const auto in_cube = scene.collision(Arm::A1, *q1);
  ASSERT_TRUE(in_cube.has_value());
  EXPECT_NE((in_cube->a + in_cube->b).find("cube_"), std::string::npos);
  // Held by arm1 where its tool is, the cube is no obstacle to arm1...
  const Eigen::Isometry3d T_tool_cube =
      (model().T_world_base[0] * robot::ArmKinematics(model().arms[0]).T_base_tool(*q1)).inverse() *
      model().T_world_cube_home;
  scene.attach_cube(Arm::A1, T_tool_cube);
  EXPECT_TRUE(scene.collision_free(Arm::A1, *q1));
  // ...and goes where arm1 goes: at arm1's viewing pose it has left the post, where arm2's tool
  // met it before.
  scene.set_joint_positions(Arm::A1, above());
  EXPECT_TRUE(scene.collision_free(Arm::A2, *q2));
  scene.detach_cube();
  scene.set_cube_pose(model().T_world_cube_home);
  const auto c = scene.collision(Arm::A2, *q2);
  ASSERT_TRUE(c.has_value());
  EXPECT_NE((c->a + c->b).find("cube_"), std::string::npos) << c->a << " / " << c->b;
}

TEST(PlanningScene, ABoxFromTheConfigIsAnObstacle) {
  PlanningSceneOptions o;
  ObstacleBox box;
  box.name = "box_in_the_way";
  box.T_world_box.translation() = model().T_world_cube_home.translation() +
                                  Eigen::Vector3d(-0.15, -0.12, 0.15);  // at arm1's jaws above
  box.half_extents_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  o.boxes.push_back(box);
  PlanningScene free_scene(model()), boxed(model(), o);
  EXPECT_TRUE(free_scene.collision_free(Arm::A1, above()));
  const auto c = boxed.collision(Arm::A1, above());
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->a == "box_in_the_way" || c->b == "box_in_the_way") << c->a << " / " << c->b;
}

}  // namespace
}  // namespace bimanip::sim
