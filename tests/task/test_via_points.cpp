// The plan's via-points (task/via_points.hpp) on the real cell, without a simulator: every point
// is a configuration of the arm that the model's kinematics put where the rule says.

#include <gtest/gtest.h>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/task/manipulation_planner.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "bimanip/task/via_points.hpp"
#include "planner_fixture.hpp"

namespace bimanip::task {
namespace {

const PlannerSetup& setup() {
  static const auto s = PlannerSetup::load();
  return *s;
}

std::vector<SkillStep> planned_steps(std::uint32_t seed) {
  const ManipulationPlan plan = plan_optimal(setup().cell(), test::random_turns(6, seed));
  EXPECT_TRUE(plan.feasible) << plan.reason;
  return to_skills(setup().cell(), plan);
}

Eigen::Isometry3d tool_at(Arm arm, const JointVector& q) {
  const robot::CellModel& model = setup().kinematics().model();
  return model.T_world_base[index(arm)] *
         robot::ArmKinematics(model.arms[index(arm)]).T_base_tool(q);
}

TEST(ViaPoints, ReachEndsAtItsPreGraspPoseAndCarriesEndAtThePlacement) {
  const ViaPointOptions o;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    std::vector<SkillStep> steps = planned_steps(seed);
    add_via_points(setup().kinematics().model(), steps, o);
    int reaches = 0, carries = 0;
    for (const SkillStep& s : steps) {
      if (s.skill == SkillKind::Reach) {
        ++reaches;
        ASSERT_FALSE(s.via.empty());
        const Eigen::Isometry3d pre =
            s.T_world_tool * Eigen::Translation3d(0, 0, -o.pre_grasp_offset_m);
        const Eigen::Isometry3d end = tool_at(s.arm, s.via.back());
        EXPECT_LT((end.translation() - pre.translation()).norm(), 1e-6);
        EXPECT_LT(Eigen::AngleAxisd(end.linear().transpose() * pre.linear()).angle(), 1e-6);
      }
      if (s.skill == SkillKind::Transfer) {
        ++carries;
        ASSERT_GE(s.via.size(), 2U);
        EXPECT_TRUE(s.via.back().isApprox(s.q_target));
        // The point before the placement is carry_lift_m straight above it.
        const Eigen::Vector3d above = tool_at(s.arm, s.via[s.via.size() - 2]).translation();
        EXPECT_NEAR((above - s.T_world_tool.translation()).z(), o.carry_lift_m, 1e-6);
        EXPECT_LT((above - s.T_world_tool.translation()).head<2>().norm(), 1e-6);
      }
      if (s.skill == SkillKind::Grasp || s.skill == SkillKind::Turn) {
        EXPECT_TRUE(s.via.empty());
      }
    }
    EXPECT_GT(reaches, 0);
    EXPECT_GT(carries, 0);
  }
}

// Ending at the look pose, the eye camera's centre is on the approach line, the pre-grasp
// offset back from the face; the pre-grasp pose stays where the look pose is out of reach.
TEST(ViaPoints, AReachThatLooksRoutesToWhereItsEyeCameraIsOnTheApproachLine) {
  ViaPointOptions o;
  o.route_to_look_pose = true;
  const robot::CellModel& model = setup().kinematics().model();
  int looks = 0, pre = 0;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    std::vector<SkillStep> steps = planned_steps(seed);
    add_via_points(model, steps, o);
    for (const SkillStep& s : steps) {
      if (s.skill != SkillKind::Reach) continue;
      const Eigen::Isometry3d T_pre =
          s.T_world_tool * Eigen::Translation3d(0, 0, -o.pre_grasp_offset_m);
      const Eigen::Isometry3d end = tool_at(s.arm, s.via.back());
      if ((end.translation() - T_pre.translation()).norm() < 1e-6) {
        ++pre;
        continue;
      }
      const robot::ArmModel& am = model.arms[index(s.arm)];
      const Eigen::Vector3d eye =
          (end * am.T_flange_tool.inverse() * am.T_flange_camera).translation();
      const Eigen::Vector3d along = T_pre.inverse() * eye;  // in the pre-grasp tool frame
      EXPECT_LT(along.head<2>().norm(), 1e-6) << along.transpose();
      EXPECT_LT(Eigen::AngleAxisd(end.linear().transpose() * T_pre.linear()).angle(), 1e-6);
      ++looks;
    }
  }
  EXPECT_GT(looks, 2 * pre) << looks << " look poses, " << pre << " pre-grasp poses";
}

TEST(ViaPoints, AReleaseLeavesToItsFarPointUnlessItIsASlide) {
  const ViaPointOptions o;
  std::vector<SkillStep> steps = planned_steps(2);
  add_via_points(setup().kinematics().model(), steps, o);
  int far = 0;
  for (const SkillStep& s : steps) {
    if (s.skill != SkillKind::Release) continue;
    if (s.purpose == StepPurpose::Slide) {
      EXPECT_TRUE(s.via.empty());
      continue;
    }
    ASSERT_EQ(s.via.size(), 1U);
    // Straight back along the approach, reach_far_m (or halfway to the pre-grasp offset).
    const Eigen::Vector3d back =
        s.T_world_tool.translation() - tool_at(s.arm, s.via[0]).translation();
    const double d = back.norm();
    EXPECT_TRUE(std::abs(d - o.reach_far_m) < 1e-6 ||
                std::abs(d - (o.reach_far_m + o.pre_grasp_offset_m) / 2) < 1e-6)
        << d;
    EXPECT_GT(back.normalized().dot(s.T_world_tool.linear().col(2)), 1 - 1e-6);
    ++far;
  }
  EXPECT_GT(far, 0);
}

TEST(ViaPoints, AnUnreachablePreGraspNamesTheStepAndTheCheck) {
  std::vector<SkillStep> steps = planned_steps(1);
  std::size_t reach = 0;
  while (steps[reach].skill != SkillKind::Reach) ++reach;
  steps[reach].T_world_tool.translation() += Eigen::Vector3d(5.0, 0, 0);  // 5 m away
  try {
    add_via_points(setup().kinematics().model(), steps);
    FAIL() << "no error";
  } catch (const ViaPointError& e) {
    EXPECT_EQ(e.step(), reach);
    EXPECT_EQ(e.check(), "pre_grasp_reachable");
    EXPECT_NE(std::string(e.what()).find("pre_grasp_reachable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bimanip::task
