// Reach: open the jaws if asked, go through the plan's joint via-points if any (a route around
// the cube), move the hand to the vicinity of the object (transit), optionally sight the cube
// with the hand's eye camera and move the goal with it (look), then along the approach line to
// the goal. Failure edges: unexpected contact (any time contact is not expected) and no contact
// (the approach ended without the contact it expected).
#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"
#include "jaw_setting.hpp"
#include "joint_path.hpp"
#include "reach_look.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

namespace {
skill::Reset stop_arm(CellIo& io, Arm arm) {
  return {"stop: hold where the command is", {}, [&io, arm](skill::State&) {
            io.controller(arm).hold();
          }};
}
}  // namespace

SkillDefinition reach_skill() {
  SkillDefinition d;
  d.name = "reach";
  d.description = "move the hand to a pre-approach pose, then along the approach line to the goal";
  d.schema = [] {
    ParameterSchema s("reach");
    s.pose("goal", std::nullopt, "tool goal pose (world, or cube frame with relative_to_cube)")
        .boolean("relative_to_cube", false, "goal is in the cube frame (cube/pose, from Localize)")
        .real("approach_distance_m", "m", 0.08, 0.0, 0.5,
              "pre-approach offset back along the approach axis")
        .real("approach_m", "m", -1.0, -1.0, 0.5,
              "the approach's length: the transit (or the look's align) ends this far back from "
              "the goal (negative: approach_distance_m)")
        .boolean("contact_expected", false, "the approach should end in contact")
        .real("contact_force_n", "N", 5.0, 0.5, 200.0, "contact threshold on the wrist force")
        .real("max_speed_mps", "m/s", 0.15, 0.01, 1.0,
              "transit speed (the approach goes at a third of it)")
        .real("max_acceleration_mps2", "m/s^2", -1.0, -1.0, 5.0,
              "transit acceleration (the look's moves and the approach too; negative: twice the "
              "speed per second, the approach's the speed per second)")
        .real("open_width_m", "m", -1.0, -1.0, 1.0,
              "open the jaws to this width first (negative: leave them)")
        .path("path", "rad", effector::kArmDof, skill::ConfigPath{},
              "joint via-points before the transit (a route around obstacles); may be empty")
        .boolean("look", false,
                 "at the pre-approach pose, sight the cube with this hand's eye camera and move "
                 "the goal as far as the cube's centre is from where expected (the hand's own "
                 "base error and the other hand's grip error cancel)")
        .boolean("servo", false,
                 "look: once sighted, servo the look pose on the cube as the eye camera sees it "
                 "(position-based visual servo, 10 Hz) until it settles, then the approach")
        .pose("cube_planned", Eigen::Isometry3d::Identity(),
              "look: where the plan has the cube for this goal (world)")
        .choice("holder", {"none", "arm1", "arm2"}, std::string("none"),
                "look: the other hand holding the cube; it is expected where that hand's "
                "measured pose and holder_T_tool_cube put it")
        .pose("holder_T_tool_cube", Eigen::Isometry3d::Identity(),
              "look: the cube in the holder's tool frame (the plan's grip)")
        .real("timeout_s", "s", 10.0, 0.05, 120.0, "longest time in each mode");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const auto goal_sig = io.space()->declare<Eigen::Isometry3d>(
        prefix + "/reach/goal", "", SignalOrigin::Internal, "world tool goal of Reach");
    const Eigen::Isometry3d goal = p.pose("goal");
    const bool relative = p.boolean("relative_to_cube");
    const bool expect = p.boolean("contact_expected");
    const double back = p.real("approach_distance_m");
    // The slow guarded stretch need not be all of the pre-approach distance, which places the
    // look poses (seen from there) and the route's end.
    const double approach = p.real("approach_m") < 0 ? back : std::min(back, p.real("approach_m"));
    const double speed = p.real("max_speed_mps");
    const bool accel_given = p.real("max_acceleration_mps2") > 0;
    const double accel = accel_given ? p.real("max_acceleration_mps2") : 2 * speed;
    const double approach_accel = accel_given ? accel : speed;
    const control::CartesianLimits transit_limits{speed, accel, 4 * speed, 8 * speed};
    const auto cube = io.cube_pose();
    const double width = p.real("open_width_m");
    if (width >= 0)
      check_jaw_width(io.cell().arms[index(arm)].gripper, "reach", "open_width_m", width);
    const JointPath route(
        io, arm, p.path("path"),
        io.space()->declare<double>(prefix + "/reach/point", "", SignalOrigin::Internal,
                                    "the route via-point the arm is heading for"));
    auto a = std::make_shared<Automaton>(fmt::format("{}.reach", prefix), io.space(),
                                         "reach the object");
    if (width >= 0) a->mode("open", "open the jaws");
    if (!route.empty()) a->mode("route", "joint motions through the via-points");
    const bool look = p.boolean("look");
    std::optional<ReachLook> looker;
    if (look) {
      std::optional<CubeHolder> holder;
      if (p.choice("holder") != "none")
        holder = CubeHolder{p.choice("holder") == "arm1" ? Arm::A1 : Arm::A2,
                            p.pose("holder_T_tool_cube")};
      ServoSettings servo;
      servo.on = p.boolean("servo");
      looker.emplace(io, arm, goal_sig, p.pose("cube_planned"), holder, back, approach,
                     transit_limits, servo);
    }
    a->mode("transit", "position-controlled move to the pre-approach pose (looking: a look pose)")
        .mode("approach", "straight line along the approach axis to the goal")
        .mode("stop", "halting: hold where the command is")
        .terminal(expect ? "in_contact" : "reached", ModeKind::Success)
        .terminal(expect ? "no_contact" : "unexpected_contact", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    if (expect) a->terminal("unexpected_contact", ModeKind::Failure);
    CellIo* iop = &io;
    const std::vector<skill::SignalRef> transit_writes =
        looker ? looker->start_writes() : std::vector<skill::SignalRef>{goal_sig};
    a->flow("transit",
            {fmt::format("Cartesian trajectory to goal * Tz(-{:g} m){}, all axes position",
                         approach, look ? " (looking: to the first look pose in reach)" : ""),
             transit_writes, [=](skill::FlowContext& c) {
               if (!c.entered) return;
               const Eigen::Isometry3d T_goal = relative ? c.x.get(cube) * goal : goal;
               if (looker) {
                 iop->move_tool_world(arm, looker->start(c.x, T_goal), transit_limits);
                 return;
               }
               c.x.set(goal_sig, T_goal);
               iop->move_tool_world(arm, T_goal * Eigen::Translation3d(0, 0, -approach),
                                    transit_limits);
             }});
    a->flow("approach", {"Cartesian straight line to the goal at a third of the speed",
                         {},
                         [=](skill::FlowContext& c) {
                           if (c.entered)
                             iop->move_tool_world(arm, c.x.get(goal_sig),
                                                  {speed / 3, approach_accel, speed, 2 * speed});
                         }});
    a->flow("stop", hold_flow(io, arm));
    const Guard contact = Guard::above("contact", s.force_norm, p.real("contact_force_n"));
    const char* first_motion = route.empty() ? "transit" : "route";
    if (width >= 0) {
      add_jaw_setting(*a, io, arm, "open", width, first_motion,
                      (Guard::above("opened", s.width, width - 0.003) &&
                       Guard::is_false("pads_free", s.any_contact))
                          .named("jaws_open"),
                      "stop");
    }
    if (!route.empty()) {
      a->flow("route", route.flow());
      a->edge("route", "unexpected_contact", contact.named("unexpected_contact"),
              stop_arm(io, arm));
      a->edge("route", "transit", route.arrived("at_route_end", {}));
      a->invariant("route", within_time("in_time", p.real("timeout_s")));
      a->halt_path("route", "stop");
    }
    a->edge("transit", "unexpected_contact", contact.named("unexpected_contact"),
            stop_arm(io, arm));
    if (looker) {
      looker->add_modes(*a, "approach", contact, stop_arm(io, arm));
      const Guard looking = Guard::above("look_pose", looker->index(), -0.5);
      a->edge("transit", "look",
              (motion_finished(io, arm, "at_look_pose") && looking).named("at_look_pose"));
      a->edge("transit", "approach",
              (motion_finished(io, arm, "at_pre_approach") && !looking).named("look_out_of_reach"));
    } else {
      a->edge("transit", "approach", motion_finished(io, arm, "at_pre_approach"));
    }
    if (expect) {
      a->edge("approach", "in_contact", contact, stop_arm(io, arm));
      a->edge("approach", "no_contact", motion_finished(io, arm, "no_contact"));
    } else {
      a->edge("approach", "unexpected_contact", contact.named("unexpected_contact"),
              stop_arm(io, arm));
      a->edge("approach", "reached", motion_finished(io, arm, "at_goal"));
    }
    a->edge("stop", "halted", Guard::after("stopped", 0.1));
    for (const char* m : {"transit", "look", "next_look", "align", "servo", "approach"}) {
      const std::string_view v(m);
      if (!look && (v == "look" || v == "next_look" || v == "align")) continue;
      if (!(look && p.boolean("servo")) && v == "servo") continue;
      a->invariant(m, within_time("in_time", p.real("timeout_s")));
      a->halt_path(m, "stop");
    }
    a->initial(width >= 0 ? "open" : first_motion);
    return a;
  };
  d.example = [](const robot::CellModel& cell, Arm arm) {
    return ParameterSet().set("goal", grasp_pose(cell, arm, cell.T_world_cube_home, 0.0095));
  };
  return d;
}

}  // namespace bimanip::skill::library
