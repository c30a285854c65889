// Turn (the paper's Reach with the gripped layer as the end effector): rotate the gripped face
// layer about the approach axis under position-force control, compliant in Fx, Fy, Fz and Tz
// with a torque set-point (as MRROC++ did), then settle it in position at the goal angle. A jam
// (torque at the set-point, no progress, or the holder feeling it) is recovered by
// wiggle-and-retry: push back briefly, then try again; when the wiggles do not free it, by
// re-seating the grip (loosen the jaws, which unloads the cube, and close them again).
// The last degrees are taken with the jaws eased open: the layer's lock snaps it the final 2
// degrees in a few milliseconds, faster than any servo can follow, and a hand gripping it is
// dragged through its own inertia (7 N m on the wrist sensor); with a gap between jaws and layer
// the click moves the layer alone, and the jaws close on it again where it locked.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string_view>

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
        .real("torque_nm", "N m", 1.8, 0.1, 20.0,
              "torque set-point about the approach axis (against a jammed layer its regulation "
              "peaks up to 0.5 N m over it)")
        .real("torque_ramp_s", "s", 0.2, 0.0, 2.0,
              "the set-point rises over this long (a hand meeting a jam with the whole torque "
              "from rest overshoots it)")
        .real("damping", "N m s/rad", 1.5, 0.1, 50.0,
              "position_force: admittance damping about z; a free layer turns at (torque - "
              "friction) / damping")
        .real("jam_torque_nm", "N m", 1.6, 0.05, 20.0,
              "torque at which a stalled turn counts as jammed")
        .real("stall_angle_rad", "rad", 0.2, 0.01, 1.0, "progress below which the turn is stalled")
        .real("jam_time_s", "s", 0.3, 0.02, 10.0, "how long the stall must last")
        .real("wiggle_torque_nm", "N m", 1.0, 0.05, 20.0, "reverse torque of the wiggle")
        .real("wiggle_time_s", "s", 0.4, 0.02, 10.0, "how long the wiggle pushes back")
        .integer("max_retries", 2, 0, 10, "wiggle-and-retry attempts before the jam is a failure")
        .integer("reseats", 0, 0, 10,
                 "after the wiggles: loosen the jaws and grip again (unloading the cube), then "
                 "wiggle again; this many times before the jam is a failure. A pad slipping off "
                 "the layer re-seats the grip the same way, from the same count")
        .real("reseat_open_m", "m", 0.006, 0.001, 0.03, "how far the jaws open to re-seat")
        .real("grip_force_n", "N", 40.0, 1.0, 200.0, "grip force of the re-seated grasp")
        .real("tolerance_rad", "rad", 0.08, 0.001, 0.5,
              "angle short of the goal at which settling starts")
        .real("click_gap_m", "m", 0.005, 0.0, 0.01,
              "position_force: how far the jaws ease open before the settle, so that the layer's "
              "lock clicks it into place alone (0: settle gripped). The lock catches 2 deg short "
              "of the quarter and snaps the rest in ~30 ms; 3 mm on the face diagonal leaves "
              "the jaws 2.1 deg of play, and a stiff lock then drags both hands (2.9 N m, 23 N: "
              "campaign seed 507); 5 mm leaves 3.6 deg")
        .real("settle_speed_radps", "rad/s", 1.0, 0.05, 6.0, "turn rate of the settle")
        .real("timeout_s", "s", 20.0, 0.1, 300.0, "longest time in each mode")
        .choice("control", {"position_force", "position"}, std::string("position_force"),
                "position_force: compliant in Fx Fy Fz, torque set-point about z (the paper's); "
                "position: every axis position-controlled (the rigid baseline)")
        .real("speed_radps", "rad/s", 1.5, 0.05, 6.0, "turn rate of the position-controlled turn")
        .boolean("align_axis", false,
                 "position_force: compliant (zero torque) about x and y as well, so the wrist's "
                 "axis aligns with the layer's")
        .choice("holder", {"none", "arm1", "arm2"}, std::string("none"),
                "the arm holding the object; its reaction torque at jam_torque_nm also means a "
                "jam")
        .boolean("follow_plan", false,
                 "position control turns from planned_start (the plan's grasp pose), not from "
                 "where the hand is: the rigid arm tracks the planned trajectory")
        .pose("planned_start", Eigen::Isometry3d::Identity(),
              "the planned tool pose at the start of the turn (world), for follow_plan")
        .real("angle_tolerance_rad", "rad", 0.05, 0.001, 0.5,
              "the turner's tool must end turned this near the goal angle")
        .real("min_resistance_nm", "N m", 0.0, 0.0, 10.0,
              "the turner must have felt the layer resist this much (else no layer turned); 0: "
              "not checked (the break-away peak lasts a few ms, between macro-steps)")
        .real("max_width_change_m", "m", 0.003, 0.0005, 0.05,
              "a jaw width change beyond this means the jaws slid over the cube");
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
    const auto start_pose =
        sp.declare<Eigen::Isometry3d>(prefix + "/turn/start_pose", "", SignalOrigin::Internal);
    const auto retries = sp.declare<double>(prefix + "/turn/retries", "", SignalOrigin::Internal);
    const auto reseats = sp.declare<double>(prefix + "/turn/reseats", "", SignalOrigin::Internal);
    const auto start_width =
        sp.declare<double>(prefix + "/turn/start_width", "m", SignalOrigin::Internal);
    const auto felt =
        sp.declare<double>(prefix + "/turn/peak_torque", "N m", SignalOrigin::Internal,
                           "largest torque the turner applied in the turn's sense");
    const double sign = angle > 0 ? 1.0 : -1.0;
    const double torque = p.real("torque_nm");
    const double wiggle = p.real("wiggle_torque_nm");
    const bool rigid = p.choice("control") == "position";
    const double click_gap = rigid ? 0.0 : p.real("click_gap_m");
    const double damping = p.real("damping"), torque_ramp = p.real("torque_ramp_s");
    const double settle_speed = p.real("settle_speed_radps");
    const double speed = p.real("speed_radps");
    const bool align = p.boolean("align_axis");
    auto a = std::make_shared<Automaton>(fmt::format("{}.turn", prefix), io.space(),
                                         "turn the gripped layer");
    a->mode("begin", "remember where the turn starts")
        .mode("rotate", "compliant in Fx Fy Fz, torque set-point about z")
        .mode("wiggle", "push back briefly to free a jammed layer")
        .mode("loosen", "unload the torque and open the jaws a little (the cube stays held)")
        .mode("regrip", "close the jaws again with the grip force")
        .mode("settle",
              "position-controlled about z to the exact goal angle, still compliant in x y z")
        .mode("unload", "halting: drop the torque, stay compliant")
        .terminal("turned", ModeKind::Success)
        .terminal("jammed", ModeKind::Failure)
        .terminal("lost_grip", ModeKind::Failure)
        .terminal("wrong_angle", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    CellIo* iop = &io;
    // Every turning mode keeps the peak of the torque the layer resisted with.
    const auto record_felt = [=](skill::FlowContext& c) {
      c.x.set(felt, std::max(c.x.get(felt), sign * c.x.get(s.applied_tz)));
    };
    // The set-point rises over torque_ramp_s: a hand that meets a jammed layer with the whole
    // torque from rest overshoots it (by 0.7 N m at 2 N m), a ramped one does not.
    const auto torque_mode = [=](double setpoint) {
      return [=](skill::FlowContext& c) {
        record_felt(c);
        if (c.entered) iop->controller(arm).hold();
        if (!c.entered && c.time_in_mode > torque_ramp) return;
        const double share =
            torque_ramp > 0 ? std::min(1.0, (c.time_in_mode + c.dt) / torque_ramp) : 1.0;
        control::AxisSettings axes = control::compliant_turn(share * setpoint);
        axes[5].damping = damping;
        // Zero torque about x and y too: the wrist's axis follows the layer's instead of binding
        // it when the two are not quite parallel (a base off by half a degree).
        if (align)
          axes[3] = axes[4] = control::AxisSetting{control::AxisMode::Force, 0.0, 0.0, 4.0, 0.02};
        iop->controller(arm).set_axes(axes);
      };
    };
    const bool follow_plan = p.boolean("follow_plan");
    const Eigen::Isometry3d planned = p.pose("planned_start");
    const auto rigid_turn = [=](skill::FlowContext& c) {
      record_felt(c);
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
               {felt},
               rigid_turn});
    } else {
      a->flow("rotate",
              {fmt::format("admittance: Fx = Fy = Fz = 0 N, Tz = {:g} N m", sign * torque),
               {felt},
               torque_mode(sign * torque)});
    }
    a->flow("wiggle", {fmt::format("admittance: Fx = Fy = Fz = 0 N, Tz = {:g} N m", -sign * wiggle),
                       {felt},
                       torque_mode(-sign * wiggle)});
    a->flow("unload", {"admittance: Fx = Fy = Fz = 0 N, Tz = 0 N m", {}, torque_mode(0.0)});
    a->flow("settle",
            {rigid ? fmt::format("Cartesian move to start * Rz({:g}), all axes position", angle)
                   : fmt::format("Cartesian move to the orientation start * Rz({:g}) where the "
                                 "hand is, compliant in x y z",
                                 angle),
             {felt},
             [=](skill::FlowContext& c) {
               record_felt(c);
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
               iop->move_tool_world(arm, goal, {0.05, 0.1, settle_speed, 2 * settle_speed}, axes);
             }});
    a->edge("begin", "rotate", Guard::always("start"),
            skill::Reset{"start_pose := tool pose, start_width := width, "
                         "retries := 0, peak_torque := 0",
                         {start_pose, start_width, retries, reseats, felt},
                         [=](skill::State& x) {
                           x.set(start_pose, x.get(s.tool_pose));
                           x.set(start_width, x.get(s.width));
                           x.set(retries, 0.0);
                           x.set(reseats, 0.0);
                           x.set(felt, 0.0);
                         }});
    const double goal_progress = std::abs(angle) - p.real("tolerance_rad");
    // Progress is the measured tool's rotation about its z at the start, not joint 6 alone: the
    // compliant wrist turns the tool through the whole arm's kinematics, and near some poses other
    // joints take part of it.
    const auto turned_by = [=](const skill::State& x) {
      const Eigen::Matrix3d R =
          x.get(start_pose).linear().transpose() * x.get(s.tool_pose).linear();
      double a = std::atan2(R(1, 0), R(0, 0));
      if (sign * a < -std::numbers::pi / 2) a += sign * 2 * std::numbers::pi;  // past +-pi
      return a;
    };
    const std::string progress_text =
        fmt::format("rot_z({}^-1 {})", start_pose.name(), s.tool_pose.name());
    const Guard near_goal = Guard::custom(
        "near_goal", fmt::format("{:+g} * {} >= {:g} rad", sign, progress_text, goal_progress),
        {s.tool_pose, start_pose},
        [=](const skill::GuardContext& c) { return sign * turned_by(c.x) >= goal_progress; });
    const double stall = p.real("stall_angle_rad"), jam_torque = p.real("jam_torque_nm"),
                 jam_time = p.real("jam_time_s");
    Guard jam = Guard::custom(
        "jam",
        fmt::format("{:+g} * {} >= {:g} N m and progress < {:g} rad", sign, s.applied_tz.name(),
                    jam_torque, stall),
        {s.applied_tz, s.tool_pose, start_pose}, [=](const skill::GuardContext& c) {
          return sign * c.x.get(s.applied_tz) >= jam_torque && sign * turned_by(c.x) < stall;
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
    const long max_reseats = p.integer("reseats");
    const Guard reseats_left = Guard::below("reseats_left", reseats, max_reseats - 0.5);
    // A pad that slipped off the layer (low friction, the lock's click) while the other hand holds
    // the cube: re-seat the grip (open a little, close again) and go on; it counts as a re-seat.
    const skill::Reset count_reseat{
        "reseats += 1, retries := 0", {reseats, retries}, [=](skill::State& x) {
          x.set(reseats, x.get(reseats) + 1);
          x.set(retries, 0.0);
        }};
    // (Eased, the jaws may leave the layer on purpose: no re-seat from the settle then.)
    for (const char* m : {"rotate", "settle"})
      if (click_gap == 0 || std::string_view(m) == "rotate")
        a->edge(m, "loosen", (lost && reseats_left).named("slip_reseat"), count_reseat);
    a->edge("rotate", "lost_grip", lost);
    // The jaws' width against where the turn started: eased or loosened past it, closed short of
    // it.
    const auto width_past = [=](const char* name, double extra) {
      return Guard::custom(
          name, fmt::format("{} >= {} + {:g} m", s.width.name(), start_width.name(), extra),
          {s.width, start_width}, [=](const skill::GuardContext& c) {
            return c.x.get(s.width) >= c.x.get(start_width) + extra;
          });
    };
    const double reseat_open = p.real("reseat_open_m"), grip = p.real("grip_force_n");
    // Closed past where the layer was, or on one pad only: the layer is not between the jaws any
    // more (a grip re-seats in about half a second).
    const Guard closed_on_nothing =
        (Guard::custom(
             "lost_grip",
             fmt::format("{} < {} - {:g} m", s.width.name(), start_width.name(), reseat_open),
             {s.width, start_width},
             [=](const skill::GuardContext& c) {
               return c.x.get(s.width) < c.x.get(start_width) - reseat_open;
             }) ||
         (Guard::is_false("no_pads", s.both_contacts) && Guard::after("regrip_time", 1.5)))
            .named("lost_grip");
    const auto gripped = [=](const char* name, double settle_s) {
      return (Guard::is_true("both_pads", s.both_contacts) &&
              Guard::above("pressing", s.normal_force, 0.5 * grip) &&
              Guard::after("regrip_settle", settle_s))
          .named(name);
    };
    if (click_gap > 0) {
      a->mode("ease", "hold the angle, compliant in x y z; open the jaws by the click gap");
      a->flow("ease", {fmt::format("hold, compliant in x y z; gripper width -> grip width + {:g} m",
                                   click_gap),
                       {felt},
                       [=](skill::FlowContext& c) {
                         record_felt(c);
                         if (!c.entered) return;
                         iop->controller(arm).hold();
                         iop->controller(arm).set_axes(control::compliant_translation());
                         iop->controller(arm).gripper().open(c.x.get(start_width) + click_gap);
                       }});
      a->edge("rotate", "ease", near_goal);
      a->edge("ease", "settle",
              (width_past("eased", click_gap - 0.0005) || Guard::after("ease_time", 0.3))
                  .named("eased"));
      a->invariant("ease", within_time("in_time", 3.0));
      a->halt_path("ease", "unload");
    } else {
      a->edge("rotate", "settle", near_goal);
    }
    a->edge("rotate", "wiggle",
            (jam && Guard::below("retries_left", retries, p.integer("max_retries") - 0.5))
                .named("jam_retry"),
            skill::Reset{"retries += 1", {retries}, [=](skill::State& x) {
                           x.set(retries, x.get(retries) + 1);
                         }});
    a->edge("rotate", "loosen", (jam && reseats_left).named("jam_reseat"), count_reseat);
    a->edge("rotate", "jammed", jam.named("jam_persists"));
    a->flow("loosen",
            {fmt::format("admittance Tz = 0; gripper width -> grip width + {:g} m", reseat_open),
             {},
             [=](skill::FlowContext& c) {
               torque_mode(0.0)(c);
               if (c.entered)
                 iop->controller(arm).gripper().open(c.x.get(start_width) + reseat_open);
             }});
    a->flow("regrip",
            {fmt::format("gripper close at {:g} N", grip), {}, [=](skill::FlowContext& c) {
               if (c.entered) iop->controller(arm).gripper().close(grip);
             }});
    a->edge("loosen", "regrip",
            (width_past("loosened", reseat_open - 0.002) || Guard::after("loosen_time", 0.5))
                .named("loosened"));
    a->edge("regrip", "lost_grip", closed_on_nothing);
    a->edge("regrip", "rotate", gripped("regripped", 0.3));
    for (const char* m : {"loosen", "regrip"}) {
      a->invariant(m, within_time("in_time", 3.0));
      a->halt_path(m, "unload");
    }
    a->edge("wiggle", "rotate", Guard::after("wiggled", p.real("wiggle_time_s")));
    // Confirmed by the sensors: the tool turned by the goal angle, and the layer resisted (a hand
    // that slipped round the cube, or turned nothing, shows neither).
    const double angle_tol = p.real("angle_tolerance_rad");
    const Guard at_angle = Guard::custom(
        "at_angle", fmt::format("|{} - {:g}| <= {:g} rad", progress_text, angle, angle_tol),
        {s.tool_pose, start_pose}, [=](const skill::GuardContext& c) {
          return std::abs(turned_by(c.x) - angle) <= angle_tol;
        });
    const double min_resistance = p.real("min_resistance_nm");
    const Guard settled = motion_finished(io, arm, "settled");
    Guard confirmed = settled && at_angle;
    if (min_resistance > 0) {
      const Guard resisted = Guard::above("layer_resisted", felt, min_resistance - 1e-9);
      a->terminal("nothing_turned", ModeKind::Failure);
      a->edge("settle", "nothing_turned",
              (settled && at_angle && !resisted).named("nothing_turned"));
      confirmed = confirmed && resisted;
    }
    // Turned: the hand stiffens where it is (left compliant, it would drift under the cube's weight
    // once the other hand lets go).
    const skill::Reset stiffen = hold_reset(io, arm);
    if (click_gap > 0) {
      a->mode("grip_again", "close the jaws on the layer where its lock put it");
      a->flow("grip_again",
              {fmt::format("gripper close at {:g} N", grip), {}, [=](skill::FlowContext& c) {
                 if (c.entered) iop->controller(arm).gripper().close(grip);
               }});
      a->edge("settle", "grip_again", confirmed.named("clicked"));
      a->edge("grip_again", "turned", (gripped("gripped", 0.1) && at_angle).named("turn_confirmed"),
              stiffen);
      a->edge("grip_again", "lost_grip", closed_on_nothing);
      a->invariant("grip_again", within_time("in_time", 3.0));
      a->halt_path("grip_again", "unload");
    } else {
      a->edge("settle", "turned", confirmed.named("turn_confirmed"), stiffen);
    }
    a->edge("settle", "wrong_angle", (settled && !at_angle).named("wrong_angle"));
    a->edge("unload", "halted", Guard::after("unloaded", 0.3));
    const double timeout = p.real("timeout_s");
    a->invariant("rotate", within_time("in_time", timeout));
    a->invariant("wiggle", Guard::is_true("grip_kept", s.both_contacts));
    a->invariant("settle", within_time("in_time", timeout));
    if (click_gap == 0) a->invariant("settle", Guard::is_true("grip_kept", s.both_contacts));
    // The jaws sliding over the cube open or close them as they go.
    const double max_dw = p.real("max_width_change_m");
    const auto jaws_within = [=](double tolerance) {
      return Guard::custom(
          "jaws_held",
          fmt::format("|{} - {}| <= {:g} m", s.width.name(), start_width.name(), tolerance),
          {s.width, start_width}, [=](const skill::GuardContext& c) {
            return std::abs(c.x.get(s.width) - c.x.get(start_width)) <= tolerance;
          });
    };
    for (const char* m : {"rotate", "wiggle"}) a->invariant(m, jaws_within(max_dw));
    a->invariant("settle", jaws_within(max_dw + click_gap));  // eased by the gap
    for (const char* m : {"rotate", "wiggle", "settle"}) a->halt_path(m, "unload");
    a->initial("begin");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet(); };
  return d;
}

}  // namespace bimanip::skill::library
