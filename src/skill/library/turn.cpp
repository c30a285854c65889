// Turn (the paper's Reach with the gripped layer as the end effector): rotate the gripped face
// layer about the approach axis under position-force control, compliant in Fx, Fy, Fz and Tz
// with a torque set-point (as MRROC++ did), then settle it in position at the goal angle. A jam
// (torque at the set-point, no progress) is recovered by wiggle-and-retry: push back briefly,
// then try again.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

SkillDefinition turn_skill() {
  SkillDefinition d;
  d.name = "turn";
  d.description =
      "turn the gripped layer about the approach axis with a torque set-point; wiggle and retry on "
      "a jam";
  d.schema = [] {
    ParameterSchema s("turn");
    s.real("angle_rad", "rad", std::numbers::pi / 2, -std::numbers::pi, std::numbers::pi,
           "turn angle, a multiple of pi/2")
        .real("torque_nm", "N m", 2.5, 0.1, 20.0, "torque set-point about the approach axis")
        .real("jam_torque_nm", "N m", 2.2, 0.05, 20.0,
              "torque at which a stalled turn counts as jammed")
        .real("stall_angle_rad", "rad", 0.2, 0.01, 1.0, "progress below which the turn is stalled")
        .real("jam_time_s", "s", 0.3, 0.02, 10.0, "how long the stall must last")
        .real("wiggle_torque_nm", "N m", 1.0, 0.05, 20.0, "reverse torque of the wiggle")
        .real("wiggle_time_s", "s", 0.4, 0.02, 10.0, "how long the wiggle pushes back")
        .integer("max_retries", 2, 0, 10, "wiggle-and-retry attempts before the jam is a failure")
        .real("tolerance_rad", "rad", 0.08, 0.001, 0.5,
              "angle short of the goal at which settling starts")
        .real("timeout_s", "s", 20.0, 0.1, 300.0, "longest time in each mode")
        .choice("control", {"position_force", "position"}, std::string("position_force"),
                "position_force: compliant in Fx Fy Fz, torque set-point about z (the paper's); "
                "position: every axis position-controlled (the rigid baseline)")
        .real("speed_radps", "rad/s", 1.5, 0.05, 6.0, "turn rate of the position-controlled turn")
        .choice("holder", {"none", "arm1", "arm2"}, std::string("none"),
                "the arm holding the object; its reaction torque at jam_torque_nm also means a "
                "jam")
        .boolean("follow_plan", false,
                 "position control turns from planned_start (the plan's grasp pose), not from "
                 "where the hand is: the rigid arm tracks the planned trajectory")
        .pose("planned_start", Eigen::Isometry3d::Identity(),
              "the planned tool pose at the start of the turn (world), for follow_plan");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    const double angle = p.real("angle_rad");
    const double quarters = angle / (std::numbers::pi / 2);
    if (std::abs(quarters - std::round(quarters)) > 1e-6 || std::round(quarters) == 0) {
      throw skill::ParameterError(fmt::format(
          "turn: parameter 'angle_rad' = {:g} is not a non-zero multiple of pi/2", angle));
    }
    if (p.real("jam_torque_nm") > p.real("torque_nm")) {
      throw skill::ParameterError(
          fmt::format("turn: parameter 'jam_torque_nm' = {:g} N m exceeds 'torque_nm' = {:g} N m "
                      "(a jam could never be detected)",
                      p.real("jam_torque_nm"), p.real("torque_nm")));
    }
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    auto& sp = *io.space();
    const auto start_roll =
        sp.declare<double>(prefix + "/turn/start_roll", "rad", SignalOrigin::Internal);
    const auto start_pose =
        sp.declare<Eigen::Isometry3d>(prefix + "/turn/start_pose", "", SignalOrigin::Internal);
    const auto retries = sp.declare<double>(prefix + "/turn/retries", "", SignalOrigin::Internal);
    const double sign = angle > 0 ? 1.0 : -1.0;
    const double torque = p.real("torque_nm");
    const double wiggle = p.real("wiggle_torque_nm");
    const bool rigid = p.choice("control") == "position";
    const double speed = p.real("speed_radps");
    auto a = std::make_shared<Automaton>(fmt::format("{}.turn", prefix), io.space(),
                                         "turn the gripped layer");
    a->mode("begin", "remember where the turn starts")
        .mode("rotate", "compliant in Fx Fy Fz, torque set-point about z")
        .mode("wiggle", "push back briefly to free a jammed layer")
        .mode("settle",
              "position-controlled about z to the exact goal angle, still compliant in x y z")
        .mode("unload", "halting: drop the torque, stay compliant")
        .terminal("turned", ModeKind::Success)
        .terminal("jammed", ModeKind::Failure)
        .terminal("lost_grip", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    CellIo* iop = &io;
    const auto torque_mode = [=](double setpoint) {
      return [=](skill::FlowContext& c) {
        if (!c.entered) return;
        iop->controller(arm).hold();
        iop->controller(arm).set_axes(control::compliant_turn(setpoint));
      };
    };
    const bool follow_plan = p.boolean("follow_plan");
    const Eigen::Isometry3d planned = p.pose("planned_start");
    const auto rigid_turn = [=](skill::FlowContext& c) {
      if (!c.entered) return;
      iop->controller(arm).hold();
      const Eigen::Isometry3d from = follow_plan ? planned : c.x.get(start_pose);
      iop->move_tool_world(arm, from * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()),
                           {0.05, 0.1, speed, 4 * speed});
    };
    if (rigid) {
      a->flow("rotate",
              {fmt::format("Cartesian move to start * Rz({:g}) at {:g} rad/s, all axes position",
                           angle, speed),
               {},
               rigid_turn});
    } else {
      a->flow("rotate",
              {fmt::format("admittance: Fx = Fy = Fz = 0 N, Tz = {:g} N m", sign * torque),
               {},
               torque_mode(sign * torque)});
    }
    a->flow("wiggle", {fmt::format("admittance: Fx = Fy = Fz = 0 N, Tz = {:g} N m", -sign * wiggle),
                       {},
                       torque_mode(-sign * wiggle)});
    a->flow("unload", {"admittance: Fx = Fy = Fz = 0 N, Tz = 0 N m", {}, torque_mode(0.0)});
    a->flow("settle",
            {rigid ? fmt::format("Cartesian move to start * Rz({:g}), all axes position", angle)
                   : fmt::format("Cartesian move to the orientation start * Rz({:g}) where the "
                                 "hand is, compliant in x y z",
                                 angle),
             {},
             [=](skill::FlowContext& c) {
               if (!c.entered) return;
               const control::AxisSettings axes =
                   rigid ? control::all_position() : control::compliant_translation();
               const Eigen::Isometry3d from = rigid && follow_plan ? planned : c.x.get(start_pose);
               Eigen::Isometry3d goal = from * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
               // Compliant: the grip point has orbited the layer's axis if it is not on the
               // tool's z; dragging it back to where it started would load the chain through
               // the damping (13 N at 0.5 deg of pitch), so only the angle is settled.
               if (!rigid) goal.translation() = c.x.get(s.tool_pose).translation();
               iop->controller(arm).hold();
               iop->move_tool_world(arm, goal, {0.05, 0.1, 0.5, 1.0}, axes);
             }});
    a->edge("begin", "rotate", Guard::always("start"),
            skill::Reset{"start_roll := roll, start_pose := tool pose, retries := 0",
                         {start_roll, start_pose, retries},
                         [=](skill::State& x) {
                           x.set(start_roll, x.get(s.roll));
                           x.set(start_pose, x.get(s.tool_pose));
                           x.set(retries, 0.0);
                         }});
    const double goal_progress = std::abs(angle) - p.real("tolerance_rad");
    const Guard near_goal =
        Guard::custom("near_goal",
                      fmt::format("{:+g} * ({} - {}) >= {:g} rad", sign, s.roll.name(),
                                  start_roll.name(), goal_progress),
                      {s.roll, start_roll}, [=](const skill::GuardContext& c) {
                        return sign * (c.x.get(s.roll) - c.x.get(start_roll)) >= goal_progress;
                      });
    const double stall = p.real("stall_angle_rad"), jam_torque = p.real("jam_torque_nm"),
                 jam_time = p.real("jam_time_s");
    Guard jam =
        Guard::custom("jam",
                      fmt::format("{:+g} * {} >= {:g} N m and progress < {:g} rad", sign,
                                  s.applied_tz.name(), jam_torque, stall),
                      {s.applied_tz, s.roll, start_roll}, [=](const skill::GuardContext& c) {
                        return sign * c.x.get(s.applied_tz) >= jam_torque &&
                               sign * (c.x.get(s.roll) - c.x.get(start_roll)) < stall;
                      });
    if (p.choice("holder") != "none") {
      // The torque reaching the other hand: the gripped layer does not turn on the part it
      // holds (a jammed layer, or the whole object slipping round in that hand).
      const Arm holder = p.choice("holder") == "arm1" ? Arm::A1 : Arm::A2;
      const auto& tz = io.signals(holder).applied_tz;
      const Guard reaction = Guard::custom(
          "holder_reaction", fmt::format("|{}| >= {:g} N m", tz.name(), jam_torque), {tz},
          [=](const skill::GuardContext& c) { return std::abs(c.x.get(tz)) >= jam_torque; });
      jam = (jam || reaction).named("jam");
    }
    jam = (jam && Guard::after("stalled", jam_time)).named("jam");
    const Guard lost = Guard::is_false("lost_grip", s.both_contacts);
    a->edge("rotate", "lost_grip", lost);
    a->edge("rotate", "settle", near_goal);
    a->edge("rotate", "wiggle",
            (jam && Guard::below("retries_left", retries, p.integer("max_retries") - 0.5))
                .named("jam_retry"),
            skill::Reset{"retries += 1", {retries}, [=](skill::State& x) {
                           x.set(retries, x.get(retries) + 1);
                         }});
    a->edge("rotate", "jammed", jam.named("jam_persists"));
    a->edge("wiggle", "rotate", Guard::after("wiggled", p.real("wiggle_time_s")));
    a->edge("settle", "turned", motion_finished(io, arm, "settled"));
    a->edge("unload", "halted", Guard::after("unloaded", 0.3));
    const double timeout = p.real("timeout_s");
    a->invariant("rotate", within_time("in_time", timeout));
    a->invariant("wiggle", Guard::is_true("grip_kept", s.both_contacts));
    a->invariant("settle", within_time("in_time", timeout));
    a->invariant("settle", Guard::is_true("grip_kept", s.both_contacts));
    for (const char* m : {"rotate", "wiggle", "settle"}) a->halt_path(m, "unload");
    a->initial("begin");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet(); };
  return d;
}

}  // namespace bimanip::skill::library
