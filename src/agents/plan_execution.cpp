#include "bimanip/agents/plan_execution.hpp"

#include <fmt/format.h>

#include <cmath>

#include "bimanip/cube/move.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/skill/library/joint_motion.hpp"

namespace bimanip::agents {

PlanExecution::PlanExecution(skills::CellIo& io, std::vector<task::SkillStep> steps,
                             PlanExecutionOptions options)
    : io_(&io), steps_(std::move(steps)), options_(options) {
  for (const auto& s : steps_)
    if (s.skill == task::SkillKind::Turn) ++turns_planned_;
}

std::string PlanExecution::stage_of(const task::SkillStep& step) const {
  if (step.skill == task::SkillKind::Turn)
    return fmt::format("turn {}/{} {}", turns_begun_ + 1, turns_planned_,
                       cube::format_move(cube::to_move(step.move)));
  if (turns_begun_ == 0) return "first grasp";
  if (turns_begun_ == turns_planned_) return "final release";
  return fmt::format("re-grasp before turn {}", turns_begun_ + 1);
}

effector::JointVector PlanExecution::backed_off(const task::SkillStep& step,
                                                const std::string& stage) const {
  const robot::ArmKinematics kin(io_->cell().arms[static_cast<std::size_t>(step.arm)]);
  const Eigen::Isometry3d T_base_tool =
      io_->cell().T_world_base[static_cast<std::size_t>(step.arm)].inverse() * step.T_world_tool *
      Eigen::Translation3d(0, 0, -options_.pre_grasp_offset_m);
  robot::IkFailure failure{};
  const auto q = kin.inverse_nearest(T_base_tool, step.q_target, &failure);
  if (!q)
    throw TaskFailure(stage, "pre_grasp_reachable",
                      fmt::format("arm{} cannot back off {:g} m along its approach: {}",
                                  step.arm + 1, options_.pre_grasp_offset_m, failure.message));
  return *q;
}

ArmSkill PlanExecution::motion(Arm arm, const effector::JointVector& q, const std::string& what) {
  return {arm,
          {0, what, skills::joint_motion(*io_, arm, q, options_.motion_timeout_s, 0.0, what),
           options_.motion_timeout_s + 1.0}};
}

Phase PlanExecution::phase_for(const task::SkillStep& step) {
  const Arm arm = step.arm == 0 ? Arm::A1 : Arm::A2;
  const std::string stage = stage_of(step);
  Phase p{stage,
          fmt::format("{} {} arm{} ({})", next_step_ + 1, task::skill_name(step.skill),
                      step.arm + 1, step.purpose),
          {},
          {}};
  auto jaws_open = [&] {
    return ArmSkill{arm, {0, "open", skills::open_jaws(*io_, arm, options_.open_width_m), 5.0}};
  };
  switch (step.skill) {
    case task::SkillKind::Reach:
      p.skills.push_back(jaws_open());
      p.skills.push_back(motion(arm, backed_off(step, stage), "reach"));
      break;
    case task::SkillKind::Grasp:
      p.skills.push_back(motion(arm, step.q_target, "approach"));
      p.skills.push_back(
          {arm, {0, "close", skills::close_jaws(*io_, arm, options_.grip_force_n), 5.0}});
      break;
    case task::SkillKind::Release:
      p.skills.push_back(jaws_open());
      p.skills.push_back(motion(arm, backed_off(step, stage), "retract"));
      break;
    case task::SkillKind::Transfer:
      p.skills.push_back(motion(arm, step.q_target, "transfer"));
      break;
    case task::SkillKind::Turn: {
      const effector::ArmSensors& s = io_->hardware().read(arm);
      q6_start_ = s.joints.position[5];
      TurnRecord r;
      r.index = ++turns_begun_;
      r.move = cube::format_move(cube::to_move(step.move));
      r.turner = step.arm;
      r.planned_rad = step.angle_rad;
      r.t_start_s = io_->hardware().time_s();
      turns_.push_back(r);
      in_turn_ = true;
      p.skills.push_back(motion(arm, step.q_target, "turn " + r.move));
      break;
    }
  }
  return p;
}

void PlanExecution::sample(const effector::CellHardware& hw) {
  if (!in_turn_) return;
  TurnRecord& r = turns_.back();
  const double tz = std::abs(hw.read(r.turner == 0 ? Arm::A1 : Arm::A2).wrist.torque.z());
  r.peak_torque_nm = std::max(r.peak_torque_nm, tz);
}

void PlanExecution::check_turn(double t_s) {
  in_turn_ = false;
  TurnRecord& r = turns_.back();
  r.t_end_s = t_s;
  r.measured_rad =
      io_->hardware().read(r.turner == 0 ? Arm::A1 : Arm::A2).joints.position[5] - q6_start_;
  const bool angle_ok =
      std::abs(r.measured_rad - r.planned_rad) <= options_.turn_angle_tolerance_rad;
  const bool felt = r.peak_torque_nm >= options_.turn_min_torque_nm;
  r.confirmed = angle_ok && felt;
  if (on_turn_) on_turn_(r);
  if (!angle_ok)
    throw TaskFailure(fmt::format("turn {}/{} {}", r.index, turns_planned_, r.move), "turn_angle",
                      fmt::format("arm{} joint 6 turned {:.3f} rad, planned {:.3f} rad",
                                  r.turner + 1, r.measured_rad, r.planned_rad));
  if (!felt)
    throw TaskFailure(fmt::format("turn {}/{} {}", r.index, turns_planned_, r.move),
                      "layer_resisted",
                      fmt::format("arm{} wrist torque peaked at {:.3f} N m (< {:g}): no layer "
                                  "was turned",
                                  r.turner + 1, r.peak_torque_nm, options_.turn_min_torque_nm));
}

std::optional<Phase> PlanExecution::next(const PhaseOutcome* last) {
  if (last != nullptr && in_turn_) check_turn(last->t_end_s);
  if (next_step_ >= steps_.size()) return std::nullopt;
  return phase_for(steps_[next_step_++]);
}

}  // namespace bimanip::agents
