#include "bimanip/agents/plan_execution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bimanip/cube/move.hpp"
#include "bimanip/robot/grasp.hpp"
#include "bimanip/skill/library/grasp_insertion.hpp"

namespace bimanip::agents {
namespace {

using effector::other;

skill::ConfigPath config_path(const std::vector<task::JointVector>& via) {
  return {via.begin(), via.end()};
}

// How many times the skill took edges named `edge`.
int fired(const SkillReport& k, const char* edge) {
  const auto it = k.edges_fired.find(edge);
  return it == k.edges_fired.end() ? 0 : it->second;
}

}  // namespace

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

// The step as one library skill with its parameters (plain data: the ECP builds it).
SkillCommand PlanExecution::command_for(const task::SkillStep& step) const {
  const robot::CellModel& cell = io_->cell();
  const robot::GripperModel& gm = cell.arms[index(step.arm)].gripper;
  const double insertion = skill::library::grasp_insertion_m(step.grasp.type, cell.cube_size_m, gm);
  const std::string grasp = robot::grasp_name(step.grasp);
  SkillCommand c;
  c.timeout_s = options_.skill_timeout_s;
  switch (step.skill) {
    case task::SkillKind::Reach:
      // The route ends at the pre-grasp pose; the approach ends with the jaw tips at the face.
      c.skill = "reach";
      c.label = "reach " + grasp;
      c.parameters.set("goal", step.T_world_tool * Eigen::Translation3d(0, 0, -insertion))
          .set("approach_distance_m", options_.pre_grasp_offset_m - insertion)
          .set("approach_m", options_.reach_approach_m)
          .set("open_width_m", options_.open_width_m)
          .set("path", route_sent_ ? skill::ConfigPath{} : config_path(step.via))
          .set("max_speed_mps", options_.reach_speed_mps)
          .set("max_acceleration_mps2", options_.reach_acceleration_mps2)
          .set("contact_force_n", options_.max_contact_force_n)
          .set("look", options_.look_before_grasp && io_->localizer() != nullptr)
          .set("servo", options_.servo_before_grasp)
          .set("cube_planned", step.T_world_cube);
      // The holder has not moved since its last step: its planned tool pose there and this
      // step's cube pose give its grip.
      if (holding_[other(step.arm)]) {
        c.parameters.set("holder", std::string(effector::name(other(step.arm))))
            .set("holder_T_tool_cube",
                 planned_tool_[other(step.arm)].inverse() * step.T_world_cube);
      }
      break;
    case task::SkillKind::Grasp:
      c.skill = "grasp";
      c.label = "grasp " + grasp;
      c.parameters.set("grasp_type", std::string(robot::to_string(step.grasp.type)))
          .set("insert", true)
          .set("preshape_width_m", options_.open_width_m)
          .set("object_width_m",
               robot::make_grasp(step.grasp, robot::GraspGeometry(cell)).jaw_opening_m)
          .set("grip_force_n", options_.grip_force_n)
          .set("insert_speed_mps", options_.insert_speed_mps)
          .set("insert_acceleration_mps2", options_.insert_acceleration_mps2)
          .set("compliant", holding_[other(step.arm)])
          .set("settle_s", options_.grasp_settle_s)
          .set("settled_force_ratio", options_.grasp_settled_force_ratio);
      break;
    case task::SkillKind::Turn:
      c.skill = "turn";
      c.label = "turn " + cube::format_move(cube::to_move(step.move));
      c.parameters.set("angle_rad", step.angle_rad)
          .set("holder", std::string(effector::name(other(step.arm))))
          .set("torque_nm", options_.turn_torque_nm)
          .set("damping", options_.turn_damping_nms)
          .set("jam_torque_nm", options_.jam_torque_nm)
          .set("wiggle_torque_nm", options_.wiggle_torque_nm)
          .set("max_retries", static_cast<long>(options_.jam_retries))
          .set("reseats", static_cast<long>(options_.jam_reseats))
          .set("grip_force_n", options_.grip_force_n)
          .set("control", options_.turn_control)
          .set("align_axis", options_.turn_align_axis)
          .set("tolerance_rad", options_.turn_ease_before_rad);
      break;
    case task::SkillKind::Release:
      c.skill = "release";
      c.label = "release " + grasp;
      c.parameters.set("open_width_m", options_.open_width_m)
          .set("open_fast", holding_[other(step.arm)])
          .set("retreat_m", options_.pre_grasp_offset_m)
          .set("retreat_speed_mps", options_.retreat_speed_mps)
          .set("retreat_acceleration_mps2", options_.retreat_acceleration_mps2)
          .set("path", config_path(step.via))
          .set("attached_force_n", options_.max_contact_force_n)
          .set("max_force_n", options_.max_contact_force_n);
      break;
    case task::SkillKind::Transfer:
      c.skill = "move";
      c.label = "carry the cube";
      c.parameters.set("path", config_path(step.via))
          .set("holding", true)
          .set("frame_corrected", options_.look_before_grasp)
          .set("place", step.supported)
          .set("place_force_n", 8.0)
          .set("max_force_n", options_.max_contact_force_n);
      break;
  }
  return c;
}

Phase PlanExecution::phase_for(const task::SkillStep& step) {
  Phase p{stage_of(step),
          fmt::format("{} {} {} ({})", next_step_, task::skill_name(step.skill),
                      effector::name(step.arm), task::purpose_name(step.purpose)),
          {{step.arm, command_for(step)}},
          {}};
  const bool route_sent = step.skill == task::SkillKind::Reach && route_sent_;
  route_sent_ = false;
  const bool transit =
      step.skill == task::SkillKind::Transfer ||
      ((step.skill == task::SkillKind::Reach || step.skill == task::SkillKind::Release) &&
       !step.via.empty() && !route_sent);
  const bool clear = !(transit && options_.transit_checker) || check_transit(step, p);
  // A carry that met the other arm where it stands keeps it standing: its way around was planned
  // with the other arm there (seed 3 from the table: a rerouted carry and the other arm's route
  // at once met, 75 N).
  if (step.skill == task::SkillKind::Transfer && options_.transit_checker &&
      options_.reach_during_carry && clear)
    route_during_carry(step, p);
  // A half turn by one wrist is two quarter turns: each Turn folds its admittance offset into the
  // reference when it starts, and the offset is bounded (2 rad, PositionForceConfig).
  if (step.skill == task::SkillKind::Turn && std::abs(step.angle_rad) > M_PI / 2 + 1e-6) {
    SkillCommand& first = p.skills.front().command;
    first.parameters.set("angle_rad", step.angle_rad / 2);
    p.skills.push_back(p.skills.front());
  }
  if (step.skill == task::SkillKind::Turn) {
    const effector::ArmSensors& s = io_->hardware().read(step.arm);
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
  }
  if (step.skill == task::SkillKind::Grasp) holding_[step.arm] = true;
  if (step.skill == task::SkillKind::Release) holding_[step.arm] = false;
  planned_tool_[step.arm] = step.T_world_tool;
  if (!lifts_off_post(step)) return p;
  pending_.push_back(std::move(p));
  pending_.push_back(post_lift(step, true));
  return post_lift(step, false);
}

bool PlanExecution::lifts_off_post(const task::SkillStep& step) const {
  return task::lifts_off_support(step) && options_.post_lift_m > 0 && holding_[other(step.arm)];
}

// Both hands move the cube straight up (down): the holder position-controlled, the turner
// compliant with the same move as its feed-forward (the same profile: a different one loads the
// chain through the turner's damping). Setting down, both aim 2 mm below where the cube stood; the
// holder stops where the post takes it, looking for that only in the last 6 mm.
Phase PlanExecution::post_lift(const task::SkillStep& step, bool down) const {
  const Arm holder = other(step.arm);
  const double h = options_.post_lift_m;
  const auto lift = [&](bool leads) {
    SkillCommand c;
    c.skill = "lift";
    c.label = down ? "set the cube down on the post" : "lift the cube off the post";
    c.timeout_s = options_.skill_timeout_s;
    c.parameters.set("height_m", down ? -(h + 0.002) : h)
        .set("compliant", !leads)
        .set("place", down && leads)
        .set("place_after_m", down && leads ? std::max(0.0, h - 0.004) : 0.0)
        .set("max_force_n", options_.max_contact_force_n);
    return c;
  };
  return {
      stage_of(step),
      fmt::format("{} Lift {} and {} ({})", next_step_, effector::name(holder),
                  effector::name(step.arm), down ? "set down on the post" : "lift off the post"),
      {{holder, lift(true)}, {step.arm, lift(false)}},
      {}};
}

// Where a Release's way out starts: its retreat's end, solved nearest the joints now (the joints
// now if it has no solution: the check is then of a path a little longer than the arm's).
task::JointVector PlanExecution::retreat_end(Arm arm, const task::JointVector& q) const {
  const robot::ArmKinematics& kin = io_->controller(arm).kinematics();
  const Eigen::Isometry3d T =
      kin.T_base_tool(q) * Eigen::Translation3d(0, 0, -options_.pre_grasp_offset_m);
  return kin.inverse_nearest(T, q).value_or(q);
}

// The plan checked its transits against nothing: the other arm stands where its last step left
// it, which the plan did not know (it counts the other's next Reach as moving during a carry).
bool PlanExecution::check_transit(const task::SkillStep& step, Phase& p) {
  const bool carry = step.skill == task::SkillKind::Transfer;
  const bool release = step.skill == task::SkillKind::Release;
  const effector::ArmSensors& mover = io_->hardware().read(step.arm);
  const effector::ArmSensors& other_arm = io_->hardware().read(other(step.arm));
  TransitQuery q;
  q.arm = step.arm;
  q.start = release ? retreat_end(step.arm, mover.joints.position) : mover.joints.position;
  q.via = step.via;
  q.other = other_arm.joints.position;
  q.jaw_width_m = release ? options_.open_width_m : mover.gripper.width_m;
  q.other_jaw_width_m = other_arm.gripper.width_m;
  if (carry) {
    q.cube = TransitQuery::Cube::Carried;
    q.T_tool_cube = step.T_world_tool.inverse() * step.T_world_cube;  // the grip held throughout
    q.placing = step.supported;
  } else if (holding_[other(step.arm)]) {
    q.cube = TransitQuery::Cube::HeldByOther;  // where the holder's last step put its tool
    q.T_tool_cube = planned_tool_[other(step.arm)].inverse() * step.T_world_cube;
  } else {
    q.T_world_cube = step.T_world_cube;
  }
  const TransitPath path = options_.transit_checker(q);
  if (path.blocked) throw TaskFailure(p.stage, "collision_free_path", p.name + ": " + path.detail);
  if (!path.detail.empty()) p.name += " — " + path.detail;
  if (!path.rerouted) return path.detail.empty();
  p.skills.front().command.parameters.set("path", config_path(path.via));
  ++rerouted_[carry ? 0 : release ? 2 : 1];
  return false;
}

// The plan's next step, the other arm's Reach, has its route run with the carry when the two
// timed paths keep clear of each other (the carry as it will be sent, the cube in its hand). The
// route is a Move; the Reach then starts at its end, and its look sees the cube placed.
void PlanExecution::route_during_carry(const task::SkillStep& carry, Phase& p) {
  if (next_step_ >= steps_.size()) return;
  const task::SkillStep& next = steps_[next_step_];
  if (next.skill != task::SkillKind::Reach || next.arm == carry.arm || next.via.empty()) return;
  const effector::ArmSensors& carrier = io_->hardware().read(carry.arm);
  const effector::ArmSensors& mover = io_->hardware().read(next.arm);
  TransitQuery q;
  q.arm = next.arm;
  q.start = mover.joints.position;
  q.via = next.via;
  q.other = carrier.joints.position;
  for (const Eigen::VectorXd& x : p.skills.front().command.parameters.path("path"))
    q.other_via.emplace_back(x);
  q.jaw_width_m = mover.gripper.width_m;
  q.other_jaw_width_m = carrier.gripper.width_m;
  q.cube = TransitQuery::Cube::HeldByOther;
  q.T_tool_cube = carry.T_world_tool.inverse() * carry.T_world_cube;
  q.placing = carry.supported;
  const TransitPath together = options_.transit_checker(q);
  if (together.blocked) {
    ++during_carry_[1];
    p.name +=
        fmt::format(" — {}'s next route after it: {}", effector::name(next.arm), together.detail);
    return;
  }
  SkillCommand c;
  c.skill = "move";
  c.label = "route during the carry";
  c.timeout_s = options_.skill_timeout_s;
  c.parameters.set("path", config_path(next.via)).set("max_force_n", options_.max_contact_force_n);
  p.skills.push_back({next.arm, std::move(c)});
  p.name += fmt::format(", with {}'s route to its next Reach", effector::name(next.arm));
  route_sent_ = true;
  ++during_carry_[0];
}

void PlanExecution::sample(const effector::CellHardware& hw) {
  if (!in_turn_) return;
  TurnRecord& r = turns_.back();
  // Kept up to date, so a turn that fails (and never reaches end_turn) is recorded as it stood.
  const effector::ArmSensors& s = hw.read(r.turner);
  r.measured_rad = s.joints.position[5] - q6_start_;
  r.width_change_m = s.gripper.width_m - width_start_;
  r.t_end_s = hw.time_s();
  const auto& turner = io_->controller(r.turner).applied_wrench_tool();
  r.peak_turn_torque_nm = std::max(r.peak_turn_torque_nm, std::abs(turner.torque.z()));
  effector::PerArm<Eigen::Vector3d> f;
  for (Arm a : effector::kArms) {
    const Eigen::Matrix3d R =
        io_->T_world_base(a).linear() * io_->controller(a).T_base_tool_measured().linear();
    f[a] = R * io_->controller(a).applied_wrench_tool().force;
  }
  r.peak_internal_force_n =
      std::max(r.peak_internal_force_n, 0.5 * (f[Arm::A1] - f[Arm::A2]).norm());
}

void PlanExecution::tally_turn(const PhaseOutcome& last) {
  TurnRecord& r = turns_.back();
  for (const SkillReport& k : last.skills) {
    if (k.skill != "turn") continue;
    // Each detection leads to a wiggle or a re-seat, or (the last) ends the turn as jammed.
    r.jams_recovered += fired(k, "jam_retry") + fired(k, "jam_reseat");
    r.jams_detected += fired(k, "jam_retry") + fired(k, "jam_reseat") + fired(k, "jam_persists");
    r.confirmed = k.status == skill::Status::Succeeded;
  }
}

void PlanExecution::end_turn(const PhaseOutcome& last) {
  in_turn_ = false;
  TurnRecord& r = turns_.back();
  r.t_end_s = last.t_end_s;
  const effector::ArmSensors& s = io_->hardware().read(r.turner);
  r.measured_rad = s.joints.position[5] - q6_start_;
  r.width_change_m = s.gripper.width_m - width_start_;
  if (on_turn_) on_turn_(r);
}

void PlanExecution::count_looks(const PhaseOutcome& last) {
  for (const SkillReport& k : last.skills) {
    if (k.skill != "reach") continue;
    looks_.sighted += fired(k, "sighted");
    looks_.looked_again += fired(k, "look_again");
    looks_.not_sighted += fired(k, "not_sighted");
    looks_.out_of_reach += fired(k, "look_out_of_reach");
    const auto sighted = k.edges_last_s.find("sighted");
    const auto settled = k.edges_last_s.find("converged");
    if (sighted != k.edges_last_s.end() && settled != k.edges_last_s.end()) {
      const double t = settled->second - sighted->second;
      ++looks_.servo_settled;
      looks_.servo_s += t;
      looks_.servo_max_s = std::max(looks_.servo_max_s, t);
    }
  }
}

std::optional<Phase> PlanExecution::next(const PhaseOutcome* last) {
  if (last != nullptr) count_looks(*last);
  if (last != nullptr && in_turn_) tally_turn(*last);
  if (!pending_.empty()) {
    Phase p = std::move(pending_.front());
    pending_.pop_front();
    return p;
  }
  if (last != nullptr && in_turn_) end_turn(*last);
  if (next_step_ >= steps_.size()) return std::nullopt;
  return phase_for(steps_[next_step_++]);
}

}  // namespace bimanip::agents
