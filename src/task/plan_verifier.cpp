#include "bimanip/task/plan_verifier.hpp"

#include <array>
#include <cmath>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {

constexpr double kTolM = 1e-5;
constexpr double kTolRot = 1e-5;

bool same_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() < kTolM &&
         (a.linear() - b.linear()).cwiseAbs().maxCoeff() < kTolRot;
}

struct Hand {
  bool holding = false;
  GraspId grasp;
  JointVector q = JointVector::Zero();
  bool q_known = false;
};

class Replay {
 public:
  Replay(const GraspOracle& oracle, const robot::GraspGeometry& a, const Eigen::Isometry3d& T,
         const cube::CubieCube& c)
      : oracle_(oracle), a_(a), T_world_cube_(T) {
    result_.final_cube = c;
  }

  Verification run(const std::vector<SkillStep>& steps) {
    for (std::size_t i = 0; i < steps.size() && result_.ok; ++i) {
      step_ = i;
      check(steps[i]);
    }
    return result_;
  }

 private:
  void fail(const std::string& what) {
    if (!result_.ok) return;
    result_.ok = false;
    result_.error = "step " + std::to_string(step_ + 1) + ": " + what;
  }

  bool joint_goal_ok(const SkillStep& s) {
    if (!oracle_.within_limits(s.arm, s.q_target)) {
      fail(std::string(effector::name(s.arm)) + " joint goal outside the limits");
      return false;
    }
    if (!same_pose(oracle_.forward(s.arm, s.q_target), s.T_world_tool)) {
      fail("forward kinematics of the joint goal differs from the stated tool pose");
      return false;
    }
    return true;
  }

  void check(const SkillStep& s) {
    Hand& me = hands_[s.arm];
    Hand& other = hands_[effector::other(s.arm)];
    switch (s.skill) {
      case SkillKind::Reach:
        if (me.holding) fail("Reach while holding the cube");
        joint_goal_ok(s);
        break;
      case SkillKind::Grasp: {
        if (me.holding) fail("Grasp while already holding");
        if (!joint_goal_ok(s)) return;
        const GraspId& g = s.grasp;
        if (!same_pose(oracle_.forward(s.arm, s.q_target), T_world_cube_ * T_cube_tool(g, a_)))
          fail("the gripper is not at grasp " + grasp_name(g) + " on the cube where it is");
        if (other.holding && jaws_conflict(g, other.grasp))
          fail("the jaws of the two grippers collide");
        if (other.holding && !arms_clear(s.arm, s.q_target, other.q))
          fail("the arms collide while both hold the cube");
        me = {true, g, s.q_target, true};
        ++result_.grasps_checked;
        break;
      }
      case SkillKind::Release:
        if (!me.holding) fail("Release without holding");
        me.holding = false;
        break;
      case SkillKind::Transfer: {
        if (!me.holding || other.holding) fail("Transfer needs this arm alone holding the cube");
        if (!joint_goal_ok(s)) return;
        if (!same_pose(s.T_world_tool, s.T_world_cube * T_cube_tool(me.grasp, a_)))
          fail("the carried cube is not where the transfer says");
        T_world_cube_ = s.T_world_cube;
        me.q = s.q_target;
        break;
      }
      case SkillKind::Turn:
        turn(s, me, other);
        break;
    }
    if (s.skill == SkillKind::Release && !me.holding && !other.holding) released_both_ = true;
    if (released_both_ && s.skill != SkillKind::Release && s.skill != SkillKind::Reach)
      fail("the cube was let go by both arms mid-plan");
  }

  void turn(const SkillStep& s, Hand& me, Hand& other) {
    if (!me.holding || !other.holding) return fail("Turn needs both arms holding");
    const Hand& f1 = me.grasp.type == robot::GraspType::F1 ? me : other;
    const Hand& f2 = me.grasp.type == robot::GraspType::F1 ? other : me;
    if (f1.grasp.type != robot::GraspType::F1 || f2.grasp.type != robot::GraspType::F2 ||
        f2.grasp.face != opposite(f1.grasp.face))
      return fail("Turn without an f1 and an opposite f2 grasp");
    if (!joint_goal_ok(s)) return;
    // The wrist must sweep the claimed angle: check poses along the joint-space path.
    const Eigen::Isometry3d T0 = oracle_.forward(s.arm, me.q);
    for (double u : {0.25, 0.5, 0.75, 1.0}) {
      const JointVector q = me.q + u * (s.q_target - me.q);
      const Eigen::Isometry3d expect =
          T0 * Eigen::AngleAxisd(u * s.angle_rad, Eigen::Vector3d::UnitZ());
      if (!oracle_.within_limits(s.arm, q) ||
          (oracle_.forward(s.arm, q).translation() - expect.translation()).norm() > 1e-3 ||
          (oracle_.forward(s.arm, q).linear() - expect.linear()).cwiseAbs().maxCoeff() > 1e-3)
        return fail("the wrist path does not turn the tool by the claimed angle within the limits");
    }
    const int quarters = static_cast<int>(std::lround(s.angle_rad / (M_PI / 2.0)));
    const int clockwise = ((quarters % 4) + 4) % 4;
    const cube::Face face = f1.grasp.face;
    if (&me == &f2) {  // the f2 side turned: the whole cube turned with it
      const Eigen::Isometry3d T1 = oracle_.forward(s.arm, s.q_target);
      T_world_cube_ = T1 * T0.inverse() * T_world_cube_;
    }
    if (!arms_clear(s.arm, s.q_target, other.q)) return fail("the arms collide after the turn");
    Hand& f1_hand = me.grasp.type == robot::GraspType::F1 ? me : other;
    f1_hand.grasp = turned(f1_hand.grasp, clockwise);
    me.q = s.q_target;
    cube::apply_face_turn(result_.final_cube, face, clockwise);
    if (!s.with_previous) {
      result_.turns_made.push_back({face, static_cast<std::uint8_t>(clockwise)});
      last_turn_ = {step_, s.arm};
      return;
    }
    // The second wrist of a split turn: the same face turn goes on.
    if (last_turn_.step + 1 != step_ || last_turn_.arm == s.arm || result_.turns_made.empty() ||
        result_.turns_made.back().face != face)
      return fail("a Turn with_previous does not follow the other arm's Turn of the same face");
    auto& made = result_.turns_made.back();
    made.quarter_turns = static_cast<std::uint8_t>((made.quarter_turns + clockwise) % 4);
  }

  bool arms_clear(Arm arm, const JointVector& q, const JointVector& other_q) const {
    return arm == Arm::A1 ? oracle_.arms_clear(q, other_q, nullptr)
                          : oracle_.arms_clear(other_q, q, nullptr);
  }

  const GraspOracle& oracle_;
  robot::GraspGeometry a_;
  Eigen::Isometry3d T_world_cube_;
  PerArm<Hand> hands_{};
  bool released_both_ = false;
  std::size_t step_ = 0;
  struct LastTurn {
    std::size_t step = static_cast<std::size_t>(-1);  // none yet
    Arm arm = Arm::A1;
  } last_turn_;
  Verification result_;
};

}  // namespace

Verification verify_plan(const GraspOracle& oracle, const robot::GraspGeometry& geometry,
                         const Eigen::Isometry3d& start_T_world_cube, const cube::CubieCube& start,
                         const std::vector<SkillStep>& steps) {
  return Replay(oracle, geometry, start_T_world_cube, start).run(steps);
}

}  // namespace bimanip::task
