#include "bimanip/task/skill_plan.hpp"

#include <algorithm>
#include <cmath>

namespace bimanip::task {
namespace {

// Writes the steps with their place in the two-arm schedule: a step starts when the one before
// it ends (the list order is always a valid order), except a step `concurrent` with the previous
// one, which starts with it; the next step waits for both.
class SkillWriter {
 public:
  SkillWriter(const PlanningCell& cell, std::vector<SkillStep>& out) : cell_(cell), out_(out) {}

  void reach(Arm arm, int state, double duration, StepPurpose purpose, bool concurrent = false) {
    emit(base(SkillKind::Reach, arm, state, duration, purpose), concurrent);
  }
  void grasp(Arm arm, int state, double duration, StepPurpose purpose) {
    SkillStep s = base(SkillKind::Grasp, arm, state, duration, purpose);
    s.approach_world = s.T_world_tool.linear().col(2);
    emit(s);
  }
  void release(Arm arm, int state, double duration, StepPurpose purpose, bool concurrent = false) {
    emit(base(SkillKind::Release, arm, state, duration, purpose), concurrent);
  }
  void transfer(Arm arm, int state, double duration, StepPurpose purpose) {
    emit(base(SkillKind::Transfer, arm, state, duration, purpose));
  }
  void turn(const PlannedTurn& t) {
    const TurnOption& o = t.option;
    const auto& motion = cell_.motion();
    const int placement = cell_.state(t.before.state[o.turner]).placement;
    emit(wrist_turn(t.move, o.turner, o.q_from, o.q_to, o.signed_quarters,
                    motion.turn_s(o.turner, o.q_from, o.q_to), placement));
    if (!o.split()) return;
    SkillStep partner =
        wrist_turn(t.move, other(o.turner), o.partner_from, o.partner_to, o.partner_quarters,
                   motion.turn_s(other(o.turner), o.partner_from, o.partner_to), placement);
    partner.with_previous = true;
    emit(partner, true);
  }

  void operation(const Operation& op) {
    const auto& t = cell_.motion().times();
    const double release_s = t.gripper_open_s + t.retract_s;
    const double grasp_s = t.approach_s + t.gripper_close_s;
    switch (op.kind) {
      case OpKind::Grasp: {  // from the home pose; the reach may overlap the other arm's work
        const double reach_s = cell_.motion().joint_motion_s(op.arm, cell_.layout().home_q[op.arm],
                                                             cell_.state(op.to_state).q);
        if (op.with_previous) {
          reach_at(op.arm, op.to_state, reach_s, StepPurpose::FirstGrasp, op_start_);
        } else {
          op_start_ = clock_;
          reach(op.arm, op.to_state, reach_s, StepPurpose::FirstGrasp);
        }
        grasp(op.arm, op.to_state, grasp_s, StepPurpose::FirstGrasp);
        break;
      }
      case OpKind::Slide:
        op_start_ = clock_;
        release(op.arm, op.from_state, t.gripper_open_s, StepPurpose::Slide);
        reach(op.arm, op.to_state, op.cost_s - t.gripper_open_s - t.gripper_close_s,
              StepPurpose::Slide);
        grasp(op.arm, op.to_state, t.gripper_close_s, StepPurpose::Slide);
        break;
      case OpKind::FullRegrasp:
        op_start_ = clock_;
        release(op.arm, op.from_state, release_s, StepPurpose::FullRegrasp);
        reach(op.arm, op.to_state, op.cost_s - release_s - grasp_s, StepPurpose::FullRegrasp);
        grasp(op.arm, op.to_state, grasp_s, StepPurpose::FullRegrasp);
        break;
      case OpKind::Transfer: {
        op_start_ = clock_;
        if (op.other_from == kHome) {  // first grasps: the other arm is free and reaches meanwhile
          const double grasp_s = op.other_to == kHome ? 0.0 : t.approach_s + t.gripper_close_s;
          transfer(op.arm, op.to_state, op.cost_s - grasp_s, StepPurpose::Transfer);
          if (op.other_to != kHome) {  // ... and takes its grasp at the new placement
            reach(other(op.arm), op.other_to, 0.0, StepPurpose::FirstGraspDuringCarry);
            grasp(other(op.arm), op.other_to, grasp_s, StepPurpose::FirstGrasp);
          }
          break;
        }
        release(other(op.arm), op.other_from, release_s, StepPurpose::Transfer);
        transfer(op.arm, op.to_state, cell_.motion_s(op.from_state, op.to_state),
                 StepPurpose::Transfer);
        reach(other(op.arm), op.other_to, cell_.motion_s(op.other_from, op.other_to),
              StepPurpose::TransferDuringCarry, true);
        grasp(other(op.arm), op.other_to, grasp_s, StepPurpose::Transfer);
        break;
      }
      case OpKind::Release:
        if (!op.with_previous) op_start_ = clock_;
        release(op.arm, op.from_state, release_s, StepPurpose::Release, op.with_previous);
        break;
    }
  }

  void transition(const Transition& tr) {
    for (int i = 0; i < tr.count; ++i) operation(tr.ops[static_cast<std::size_t>(i)]);
  }

 private:
  // Appends the step at its start in the schedule.
  void emit(SkillStep s, bool concurrent = false) {
    emit_at(std::move(s), concurrent ? last_start_ : clock_);
  }
  void emit_at(SkillStep s, double start) {
    s.start_s = start;
    last_start_ = start;
    clock_ = std::max(clock_, start + s.duration_s);
    out_.push_back(std::move(s));
  }
  void reach_at(Arm arm, int state, double duration, StepPurpose purpose, double start) {
    emit_at(base(SkillKind::Reach, arm, state, duration, purpose), start);
  }

  double clock_ = 0.0;       // when every step so far has ended
  double last_start_ = 0.0;  // the last step's start
  double op_start_ = 0.0;    // the current operation's first step's start

  SkillStep wrist_turn(cube::FaceTurn move, Arm arm, const JointVector& q_from,
                       const JointVector& q_to, int signed_quarters, double duration,
                       int placement) const {
    SkillStep s;
    s.skill = SkillKind::Turn;
    s.arm = arm;
    s.duration_s = duration;
    s.purpose = StepPurpose::Turn;
    s.q_target = q_to;
    s.T_world_tool = cell_.oracle().forward(arm, q_to);
    s.move = move;
    s.axis_world = cell_.oracle().forward(arm, q_from).linear().col(2);
    s.angle_rad = signed_quarters * M_PI / 2.0;
    s.T_world_cube = cell_.T_world_cube(placement);
    s.supported = cell_.supported(placement);
    return s;
  }

  SkillStep base(SkillKind kind, Arm arm, int state, double duration, StepPurpose purpose) const {
    SkillStep s;
    s.skill = kind;
    s.arm = arm;
    s.duration_s = duration;
    s.purpose = purpose;
    s.q_target = cell_.state(state).q;
    s.T_world_tool = cell_.oracle().forward(arm, s.q_target);
    s.grasp = cell_.state(state).grasp;  // what Reach and Release approach and leave
    s.T_world_cube = cell_.T_world_cube(cell_.state(state).placement);
    s.supported = cell_.supported(cell_.state(state).placement);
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

std::string_view purpose_name(StepPurpose purpose) {
  switch (purpose) {
    case StepPurpose::FirstGrasp:
      return "first grasp";
    case StepPurpose::FirstGraspDuringCarry:
      return "first grasp (during the carry)";
    case StepPurpose::Slide:
      return "slide";
    case StepPurpose::FullRegrasp:
      return "full re-grasp";
    case StepPurpose::Transfer:
      return "transfer";
    case StepPurpose::TransferDuringCarry:
      return "transfer (during the carry)";
    case StepPurpose::Turn:
      return "turn";
    case StepPurpose::Release:
      return "release";
  }
  return "?";
}

bool lifts_off_support(const SkillStep& step) {
  return step.skill == SkillKind::Turn && step.supported &&
         std::abs(step.axis_world.normalized().z()) < 0.5;
}

std::vector<SkillStep> to_skills(const PlanningCell& cell, const ManipulationPlan& plan) {
  std::vector<SkillStep> out;
  if (!plan.feasible || plan.turns.empty()) return out;
  SkillWriter w(cell, out);
  w.transition(plan.initial);
  for (std::size_t k = 0; k < plan.turns.size(); ++k) {
    if (k > 0) w.transition(plan.between[k - 1]);
    w.turn(plan.turns[k]);
  }
  w.transition(plan.release);
  return out;
}

}  // namespace bimanip::task
