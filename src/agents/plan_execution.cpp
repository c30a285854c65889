#include "bimanip/agents/plan_execution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bimanip/cube/move.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/skill/library/joint_motion.hpp"

namespace bimanip::agents {

PlanExecution::PlanExecution(skill::library::CellIo& io, std::vector<task::SkillStep> steps,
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

effector::JointVector PlanExecution::solve(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                           const effector::JointVector& seed,
                                           const std::string& stage,
                                           const std::string& what) const {
  const auto a = static_cast<std::size_t>(index(arm));
  const robot::ArmKinematics kin(io_->cell().arms[a]);
  robot::IkFailure failure{};
  const auto q =
      kin.inverse_nearest(io_->cell().T_world_base[a].inverse() * T_world_tool, seed, &failure);
  if (!q)
    throw TaskFailure(stage, what, fmt::format("{}: {}", effector::name(arm), failure.message));
  return *q;
}

effector::JointVector PlanExecution::backed_off(const task::SkillStep& step,
                                                const std::string& stage) const {
  // The planner checked this pose for every grasp it uses (task.yaml pre_grasp_offset).
  return solve(step.arm,
               step.T_world_tool * Eigen::Translation3d(0, 0, -options_.pre_grasp_offset_m),
               step.q_target, stage, "pre_grasp_reachable");
}

// From the far point of the arm's last grasp round to the far point of `step`'s: waypoints at
// reach_far_m from a centre moving from the old grasp point to the new one, the jaws pointing
// at it, about every 30 degrees of tool rotation (the roll about the jaws' axis free: the one
// nearest the previous waypoint's joints). A single joint motion between two grasps of
// different sides swings the open jaws through the cube. Nothing where a waypoint is out of
// reach at every roll (the motion then goes straight).
void PlanExecution::add_route(Phase& p, Arm arm, const task::SkillStep& step) {
  const auto& from = last_step_[index(arm)];
  if (!from || from->skill != task::SkillKind::Release || options_.reach_far_m <= 0) return;
  const auto a = static_cast<std::size_t>(index(step.arm));
  const robot::ArmKinematics kin(io_->cell().arms[a]);
  const Eigen::Isometry3d base_inv = io_->cell().T_world_base[a].inverse();
  // The jaws' axis swings along the great circle from the old approach to the new one.
  const Eigen::Matrix3d R0 = from->T_world_tool.linear();
  const Eigen::Vector3d z0 = R0.col(2), z1 = step.T_world_tool.linear().col(2);
  const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(z0, z1);
  const double angle = Eigen::AngleAxisd(swing).angle();
  const Eigen::Vector3d swing_axis = Eigen::AngleAxisd(swing).axis();
  const int n = static_cast<int>(std::ceil(angle / (M_PI / 6)));
  std::vector<ArmSkill> route;
  effector::JointVector q = from->q_target;
  for (int k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / n;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(t * angle, swing_axis).toRotationMatrix() * R0;
    const Eigen::Vector3d centre =
        (1 - t) * from->T_world_tool.translation() + t * step.T_world_tool.translation();
    std::optional<effector::JointVector> best;
    for (int roll = -5; roll <= 6; ++roll) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R * Eigen::AngleAxisd(roll * M_PI / 6, Eigen::Vector3d::UnitZ());
      T.translation() = centre - options_.reach_far_m * R.col(2);
      const auto next = kin.inverse_nearest(base_inv * T, q);
      if (next && (!best || (*next - q).cwiseAbs().maxCoeff() < (*best - q).cwiseAbs().maxCoeff()))
        best = next;
    }
    if (!best) return;
    q = *best;
    route.push_back(motion(arm, q, fmt::format("route {}/{}", k, n - 1)));
  }
  p.skills.insert(p.skills.end(), route.begin(), route.end());
}

// Up from where the cube is, across, and down onto the placement: a cube slid across its
// support would be dragged out of the jaws. Across goes by waypoints on the straight line (and
// the shortest rotation) between the two lifted tool poses, every 3 cm or 20 degrees: one joint
// motion swings the cube along a curve that dipped onto the post. Straight where a waypoint is
// out of reach.
void PlanExecution::add_transfer(Phase& p, Arm arm, const task::SkillStep& step) {
  const Eigen::Translation3d up(0, 0, options_.carry_lift_m);
  const auto& from = last_step_[index(arm)];
  if (from) {
    const Eigen::Isometry3d T0 = up * from->T_world_tool;
    const effector::JointVector q0 = solve(step.arm, T0, from->q_target, p.stage, "lift_reachable");
    p.skills.push_back(motion(arm, q0, "lift"));
    const Eigen::Isometry3d T1 = up * step.T_world_tool;
    const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
    const int n =
        static_cast<int>(std::max(std::ceil(r0.angularDistance(r1) / (M_PI / 9)),
                                  std::ceil((T1.translation() - T0.translation()).norm() / 0.03)));
    const auto a = static_cast<std::size_t>(index(step.arm));
    const robot::ArmKinematics kin(io_->cell().arms[a]);
    std::vector<ArmSkill> path;
    effector::JointVector q = q0;
    for (int k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = r0.slerp(t, r1).toRotationMatrix();
      T.translation() = (1 - t) * T0.translation() + t * T1.translation();
      const auto next = kin.inverse_nearest(io_->cell().T_world_base[a].inverse() * T, q);
      if (!next || (*next - q).cwiseAbs().maxCoeff() > 0.5) {
        path.clear();
        break;
      }
      q = *next;
      path.push_back(motion(arm, q, fmt::format("carry {}/{}", k, n)));
    }
    p.skills.insert(p.skills.end(), path.begin(), path.end());
  }
  p.skills.push_back(motion(
      arm, solve(step.arm, up * step.T_world_tool, step.q_target, p.stage, "carry_reachable"),
      "carry"));
  p.skills.push_back(motion(arm, step.q_target, "place"));
}

ArmSkill PlanExecution::motion(Arm arm, const effector::JointVector& q, const std::string& what) {
  return {
      arm,
      {0, what, skill::library::joint_motion(*io_, arm, q, options_.motion_timeout_s, 0.0, what),
       options_.motion_timeout_s + 1.0}};
}

Phase PlanExecution::phase_for(const task::SkillStep& step) {
  const Arm arm = step.arm;
  const std::string stage = stage_of(step);
  Phase p{stage,
          fmt::format("{} {} {} ({})", next_step_, task::skill_name(step.skill),
                      effector::name(arm), task::purpose_name(step.purpose)),
          {},
          {}};
  auto jaws_open = [&] {
    return ArmSkill{arm,
                    {0, "open", skill::library::open_jaws(*io_, arm, options_.open_width_m), 5.0}};
  };
  // The point reach_far_m back along the approach or, where a joint limit forbids it, halfway
  // between there and the pre-grasp pose (else none).
  auto far_point = [&](const char* what) {
    if (options_.reach_far_m <= options_.pre_grasp_offset_m) return;
    for (double d :
         {options_.reach_far_m, (options_.reach_far_m + options_.pre_grasp_offset_m) / 2})
      try {
        p.skills.push_back(
            motion(arm,
                   solve(step.arm, step.T_world_tool * Eigen::Translation3d(0, 0, -d),
                         step.q_target, stage, "far_point_reachable"),
                   what));
        return;
      } catch (const TaskFailure&) {
      }
  };
  switch (step.skill) {
    case task::SkillKind::Reach:
      p.skills.push_back(jaws_open());
      if (step.purpose != task::StepPurpose::Slide) add_route(p, arm, step);
      // From the arm's start pose, twice as far back first: the motion straight to the far
      // point swept the gripper through the other arm holding the cube at the turning site.
      if (!last_step_[index(arm)]) try {
          p.skills.push_back(motion(
              arm,
              solve(step.arm,
                    step.T_world_tool * Eigen::Translation3d(0, 0, -2 * options_.reach_far_m),
                    step.q_target, stage, "far_point_reachable"),
              "reach farther"));
        } catch (const TaskFailure&) {
        }
      far_point("reach far");
      p.skills.push_back(motion(arm, backed_off(step, stage), "reach"));
      break;
    case task::SkillKind::Grasp:
      p.skills.push_back(motion(arm, step.q_target, "approach"));
      p.skills.push_back(
          {arm,
           {0, "close",
            skill::library::close_jaws(*io_, arm, options_.grip_force_n, options_.min_pad_force_n),
            5.0}});
      break;
    case task::SkillKind::Release:
      p.skills.push_back(jaws_open());
      p.skills.push_back(motion(arm, backed_off(step, stage), "retract"));
      // Out of the way: the other arm may carry the cube next, and the open jaws 6 cm off it
      // would be in the cube's path (a slide comes straight back instead).
      if (step.purpose != task::StepPurpose::Slide) far_point("retract far");
      break;
    case task::SkillKind::Transfer:
      add_transfer(p, arm, step);
      break;
    case task::SkillKind::Turn: {
      const effector::ArmSensors& s = io_->hardware().read(arm);
      q6_start_ = s.joints.position[5];
      width_start_ = s.gripper.width_m;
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
  last_step_[index(arm)] = step;
  return p;
}

void PlanExecution::sample(const effector::CellHardware& hw) {
  if (!in_turn_) return;
  TurnRecord& r = turns_.back();
  const double tz = std::abs(hw.read(r.turner).wrist.torque.z());
  r.peak_torque_nm = std::max(r.peak_torque_nm, tz);
}

void PlanExecution::check_turn(double t_s) {
  in_turn_ = false;
  TurnRecord& r = turns_.back();
  r.t_end_s = t_s;
  const effector::ArmSensors& s = io_->hardware().read(r.turner);
  r.measured_rad = s.joints.position[5] - q6_start_;
  r.width_change_m = s.gripper.width_m - width_start_;
  const bool held = std::abs(r.width_change_m) <= options_.turn_max_width_change_m;
  const bool angle_ok =
      std::abs(r.measured_rad - r.planned_rad) <= options_.turn_angle_tolerance_rad;
  const bool felt = r.peak_torque_nm >= options_.turn_min_torque_nm;
  r.confirmed = angle_ok && felt && held;
  if (on_turn_) on_turn_(r);
  if (!angle_ok)
    throw TaskFailure(fmt::format("turn {}/{} {}", r.index, turns_planned_, r.move), "turn_angle",
                      fmt::format("{} joint 6 turned {:.3f} rad, planned {:.3f} rad",
                                  effector::name(r.turner), r.measured_rad, r.planned_rad));
  if (!held)
    throw TaskFailure(fmt::format("turn {}/{} {}", r.index, turns_planned_, r.move), "jaws_held",
                      fmt::format("{} jaw width changed by {:.1f} mm during the turn: the jaws "
                                  "slid over the cube",
                                  effector::name(r.turner), 1000 * r.width_change_m));
  if (!felt)
    throw TaskFailure(
        fmt::format("turn {}/{} {}", r.index, turns_planned_, r.move), "layer_resisted",
        fmt::format("{} wrist torque peaked at {:.3f} N m (< {:g}): no layer "
                    "was turned",
                    effector::name(r.turner), r.peak_torque_nm, options_.turn_min_torque_nm));
}

std::optional<Phase> PlanExecution::next(const PhaseOutcome* last) {
  if (last != nullptr && in_turn_) check_turn(last->t_end_s);
  if (next_step_ >= steps_.size()) return std::nullopt;
  return phase_for(steps_[next_step_++]);
}

}  // namespace bimanip::agents
