#include "bimanip/task/skill_plan.hpp"

#include <algorithm>

namespace bimanip::task {
namespace {

class SkillWriter {
 public:
  SkillWriter(const PlanningCell& cell, std::vector<SkillStep>& out) : cell_(cell), out_(out) {}

  void reach(int arm, int state, double duration, const std::string& purpose) {
    SkillStep s = base(SkillKind::Reach, arm, state, duration, purpose);
    out_.push_back(s);
  }
  void grasp(int arm, int state, double duration, const std::string& purpose) {
    SkillStep s = base(SkillKind::Grasp, arm, state, duration, purpose);
    const ArmState& a = cell_.state(state);
    s.grasp_type = a.grasp.type;
    s.cube_face = a.grasp.side;
    s.roll = a.grasp.roll;
    s.approach_world = s.T_world_tool.linear().col(2);
    out_.push_back(s);
  }
  void release(int arm, int state, double duration, const std::string& purpose) {
    out_.push_back(base(SkillKind::Release, arm, state, duration, purpose));
  }
  void transfer(int arm, int state, double duration, const std::string& purpose) {
    SkillStep s = base(SkillKind::Transfer, arm, state, duration, purpose);
    s.T_world_cube = cell_.T_world_cube(cell_.state(state).placement);
    out_.push_back(s);
  }
  void turn(const PlannedTurn& t) {
    const TurnOption& o = t.option;
    out_.push_back(wrist_turn(t.move, o.turner, o.q_from, o.q_to, o.signed_quarters, o.cost_s));
    if (!o.split()) return;
    SkillStep partner =
        wrist_turn(t.move, 1 - o.turner, o.partner_from, o.partner_to, o.partner_quarters, 0.0);
    partner.with_previous = true;
    out_.push_back(partner);
  }

  void operation(const Operation& op, const std::string& context) {
    const auto& t = cell_.motion().times();
    switch (op.kind) {
      case OpKind::Grasp: {
        const double close = t.approach_s + t.gripper_close_s;
        reach(op.arm, op.to_state, std::max(0.0, op.cost_s - close), context);
        grasp(op.arm, op.to_state, close, context);
        break;
      }
      case OpKind::Slide:
        release(op.arm, op.from_state, t.gripper_open_s, "slide");
        reach(op.arm, op.to_state, op.cost_s - t.gripper_open_s - t.gripper_close_s, "slide");
        grasp(op.arm, op.to_state, t.gripper_close_s, "slide");
        break;
      case OpKind::FullRegrasp: {
        const double release_s = t.gripper_open_s + t.retract_s;
        const double grasp_s = t.approach_s + t.gripper_close_s;
        release(op.arm, op.from_state, release_s, "full re-grasp");
        reach(op.arm, op.to_state, op.cost_s - release_s - grasp_s, "full re-grasp");
        grasp(op.arm, op.to_state, grasp_s, "full re-grasp");
        break;
      }
      case OpKind::Transfer: {
        if (op.other_from < 0) {  // first grasps: the other arm is still free and reaches meanwhile
          transfer(op.arm, op.to_state, op.cost_s, "transfer");
          break;
        }
        const double release_s = t.gripper_open_s + t.retract_s;
        const double grasp_s = t.approach_s + t.gripper_close_s;
        release(1 - op.arm, op.other_from, release_s, "transfer");
        transfer(op.arm, op.to_state, op.cost_s - release_s - grasp_s, "transfer");
        reach(1 - op.arm, op.other_to, 0.0, "transfer (during the carry)");
        grasp(1 - op.arm, op.other_to, grasp_s, "transfer");
        break;
      }
      case OpKind::Release:
        release(op.arm, op.from_state, op.cost_s, "release");
        break;
    }
  }

  void transition(const Transition& tr, const std::string& context) {
    for (int i = 0; i < tr.count; ++i) operation(tr.ops[static_cast<std::size_t>(i)], context);
  }

 private:
  SkillStep wrist_turn(cube::FaceTurn move, int arm, const JointVector& q_from,
                       const JointVector& q_to, int signed_quarters, double duration) const {
    SkillStep s;
    s.skill = SkillKind::Turn;
    s.arm = arm;
    s.duration_s = duration;
    s.purpose = "turn";
    s.q_target = q_to;
    s.T_world_tool = cell_.oracle().forward(arm, q_to);
    s.move = move;
    s.axis_world = cell_.oracle().forward(arm, q_from).linear().col(2);
    s.angle_rad = signed_quarters * M_PI / 2.0;
    return s;
  }

  SkillStep base(SkillKind kind, int arm, int state, double duration,
                 const std::string& purpose) const {
    SkillStep s;
    s.skill = kind;
    s.arm = arm;
    s.duration_s = duration;
    s.purpose = purpose;
    s.q_target = cell_.state(state).q;
    s.T_world_tool = cell_.oracle().forward(arm, s.q_target);
    return s;
  }

  const PlanningCell& cell_;
  std::vector<SkillStep>& out_;
};

}  // namespace

std::string_view skill_name(SkillKind kind) {
  switch (kind) {
    case SkillKind::Reach:
      return "Reach";
    case SkillKind::Grasp:
      return "Grasp";
    case SkillKind::Turn:
      return "Turn";
    case SkillKind::Release:
      return "Release";
    case SkillKind::Transfer:
      return "Transfer";
  }
  return "?";
}

std::vector<SkillStep> to_skills(const PlanningCell& cell, const ManipulationPlan& plan) {
  std::vector<SkillStep> out;
  if (!plan.feasible || plan.turns.empty()) return out;
  SkillWriter w(cell, out);
  w.transition(plan.initial, "first grasp");
  for (std::size_t k = 0; k < plan.turns.size(); ++k) {
    if (k > 0) w.transition(plan.between[k - 1], "re-grasp");
    w.turn(plan.turns[k]);
  }
  w.transition(plan.release, "release");
  return out;
}

}  // namespace bimanip::task
