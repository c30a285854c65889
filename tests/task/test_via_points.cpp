// The plan's via-points (task/via_points.hpp) on the real cell, without a simulator: every point
// is a configuration of the arm that the model's kinematics put where the rule says.

#include <gtest/gtest.h>

#include <cmath>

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

TEST(ViaPoints, ReachEndsAtItsPreGraspPoseAndCarriesLiftAndLandOnlyAtASupport) {
  const ViaPointOptions o;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    std::vector<SkillStep> steps = planned_steps(seed);
    add_via_points(setup().kinematics().model(), steps, o);
    int reaches = 0, carries = 0, mid_air = 0;
    effector::PerArm<const SkillStep*> last{nullptr, nullptr};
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
        ASSERT_GE(s.via.size(), s.supported ? 2U : 1U);
        EXPECT_TRUE(s.via.back().isApprox(s.q_target));
        // Onto a support, the point before the placement is carry_lift_m straight above it; off
        // one, the first point is that far above where the holder took the cube. In mid-air,
        // neither: the line goes straight from one placement to the other.
        const auto lifted = [&](const JointVector& q, const Eigen::Isometry3d& T) {
          const Eigen::Vector3d d = tool_at(s.arm, q).translation() - T.translation();
          return std::abs(d.z() - o.carry_lift_m) < 1e-6 && d.head<2>().norm() < 1e-6;
        };
        if (s.via.size() >= 2) {
          EXPECT_EQ(lifted(s.via[s.via.size() - 2], s.T_world_tool), s.supported);
        }
        const SkillStep* before = last[s.arm];
        ASSERT_NE(before, nullptr);
        EXPECT_EQ(lifted(s.via.front(), before->T_world_tool), before->supported);
        if (!s.supported && !before->supported) ++mid_air;
      }
      last[s.arm] = &s;
      if (s.skill == SkillKind::Grasp || s.skill == SkillKind::Turn) {
        EXPECT_TRUE(s.via.empty());
      }
    }
    EXPECT_GT(reaches, 0);
    EXPECT_GT(carries, mid_air);
    EXPECT_GT(mid_air, 0);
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

// A route from a Release round to the next grasp: each waypoint's roll is the one nearest the
// straight joint line between the two grasps, so the wrist turns one way (it swung 0.5 rad back
// before 1.5 rad forward on seed 1); from its last waypoint it goes on to its end without the far
// point on the new approach (a stop there and back out), which only a Reach without a route has.
TEST(ViaPoints, ARouteTurnsTheWristOneWayAndSkipsTheFarPoint) {
  const ViaPointOptions o;
  int routes = 0;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    std::vector<SkillStep> steps = planned_steps(seed);
    add_via_points(setup().kinematics().model(), steps, o);
    effector::PerArm<const SkillStep*> last{nullptr, nullptr};
    for (const SkillStep& s : steps) {
      const SkillStep* before = last[s.arm];
      last[s.arm] = &s;
      if (s.skill != SkillKind::Reach || before == nullptr || before->skill != SkillKind::Release ||
          s.via.size() < 2)
        continue;
      ++routes;
      const double q6_from = before->q_target[5], q6_to = s.q_target[5];
      for (std::size_t k = 0; k + 1 < s.via.size(); ++k) {
        // Within a roll step of the wrist's straight way from one grasp to the other.
        EXPECT_GE(s.via[k][5], std::min(q6_from, q6_to) - M_PI / 6) << "step " << k;
        EXPECT_LE(s.via[k][5], std::max(q6_from, q6_to) + M_PI / 6) << "step " << k;
        const Eigen::Vector3d back =
            s.T_world_tool.translation() - tool_at(s.arm, s.via[k]).translation();
        const bool far = back.normalized().dot(s.T_world_tool.linear().col(2)) > 1 - 1e-6 &&
                         std::abs(back.norm() - o.reach_far_m) < 1e-6;
        if (far) {
          EXPECT_EQ(s.via.size(), 2U) << "a far point with a route";
        }
      }
    }
  }
  EXPECT_GT(routes, 3);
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
