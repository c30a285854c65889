// Lift: a straight vertical move of the held object, its orientation kept, by one hand or, in a
// closed chain, by both at once: the holder position-controlled, the other hand compliant in
// x y z and about its approach axis with the same move as its feed-forward (same height and
// limits, so the same profile; its admittance takes up what differs). Stiff about that axis, the
// follower twisted the layer it holds against its lock (2.7 N m spikes every 0.26 s, campaign
// seed 47, a base 0.47 deg off). Setting down ends where the support takes the object's
// weight; an unexpected contact or a pad losing contact ends it as a failure.
#include <fmt/format.h>

#include <cmath>

#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

SkillDefinition lift_skill() {
  SkillDefinition d;
  d.name = "lift";
  d.description = "straight vertical move of the held object, alone or with the other hand";
  d.schema = [] {
    ParameterSchema s("lift");
    s.real("height_m", "m", 0.015, -0.1, 0.1,
           "how far the tool moves up in the world (negative: down), orientation kept")
        .real("speed_mps", "m/s", 0.05, 0.001, 0.2, "the move's top speed")
        .real("acceleration_mps2", "m/s^2", 0.1, 0.01, 1.0, "the move's acceleration")
        .boolean("compliant", false,
                 "compliant in x y z and about z (zero torque), the move a feed-forward: the other "
                 "hand lifts the object too, position-controlled, with the same height and limits")
        .boolean("place", false,
                 "the move puts the object down on a support: an upward force on the hand over "
                 "place_force_n more than at the start means it has landed (stop, success)")
        .real("place_force_n", "N", 3.0, 0.5, 50.0, "the upward force that means it landed")
        .real("place_after_m", "m", 0.0, 0.0, 0.1,
              "place: the landing is looked for once the hand has come down this far (the "
              "closed chain's own forces are no landing)")
        .real("max_force_n", "N", 15.0, 0.5, 500.0, "wrist force that means an unexpected contact")
        .real("timeout_s", "s", 5.0, 0.1, 60.0, "longest time in each mode");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    const double height = p.real("height_m");
    if (std::abs(height) < 1e-4)
      throw skill::ParameterError("lift: parameter 'height_m' is zero (under 0.1 mm)");
    const bool compliant = p.boolean("compliant");
    const bool place = p.boolean("place");
    if (place && height > 0)
      throw skill::ParameterError("lift: 'place' needs a downward move (negative 'height_m')");
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const auto start_up =
        io.space()->declare<double>(prefix + "/lift/start_up_force", "N", SignalOrigin::Internal,
                                    "the upward force on the hand (world z) when the move began");
    const auto start_z =
        io.space()->declare<double>(prefix + "/lift/start_z", "m", SignalOrigin::Internal,
                                    "the tool's height when the move began");
    auto a = std::make_shared<Automaton>(fmt::format("{}.lift", prefix), io.space(),
                                         "straight vertical move of the held object");
    a->mode("move", compliant
                        ? "Cartesian move up, compliant in x y z and Tz (the other hand leads)"
                        : "Cartesian move up, all axes position")
        .mode("stop", "halting: hold where the command is")
        .terminal("lifted", ModeKind::Success)
        .terminal("unexpected_contact", ModeKind::Failure)
        .terminal("dropped", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    if (place) a->terminal("placed", ModeKind::Success);
    CellIo* iop = &io;
    const auto up_force = [sig = s.force, pose = s.tool_pose](const skill::State& x) {
      return (x.get(pose).linear() * x.get(sig)).z();
    };
    const control::CartesianLimits limits{p.real("speed_mps"), p.real("acceleration_mps2"), 0.5,
                                          1.0};
    a->flow("move", {fmt::format("Cartesian move {:+g} m along world z{}", height,
                                 compliant ? ", compliant in x y z and Tz" : ""),
                     {start_up, start_z},
                     [=](skill::FlowContext& c) {
                       if (!c.entered) return;
                       c.x.set(start_up, up_force(c.x));
                       c.x.set(start_z, c.x.get(s.tool_pose).translation().z());
                       iop->controller(arm).hold();
                       Eigen::Isometry3d T =
                           iop->T_world_base(arm) * iop->controller(arm).T_base_tool_commanded();
                       T.translation().z() += height;
                       iop->move_tool_world(
                           arm, T, limits,
                           compliant ? control::compliant_turn(0.0) : control::all_position());
                     }});
    a->flow("stop", hold_flow(io, arm));
    // Ended: the hand stiffens where it is (a compliant one would drift under the object's weight
    // once the other hand lets go).
    const skill::Reset stiffen = hold_reset(io, arm);
    if (place) {
      const double landed_at = p.real("place_force_n"), after = p.real("place_after_m");
      const auto pose = s.tool_pose;
      a->edge(
          "move", "placed",
          Guard::custom("landed",
                        fmt::format("down by {:g} m or more and upward force on the hand >= "
                                    "start + {:g} N",
                                    after, landed_at),
                        {s.force, pose, start_up, start_z},
                        [=](const skill::GuardContext& c) {
                          const double down = c.x.get(start_z) - c.x.get(pose).translation().z();
                          return down >= after && up_force(c.x) >= c.x.get(start_up) + landed_at;
                        }),
          stiffen);
    }
    a->edge("move", "unexpected_contact",
            Guard::above("unexpected_contact", s.force_norm, p.real("max_force_n")));
    a->edge("move", "dropped", Guard::is_false("grip_kept", s.both_contacts));
    a->edge("move", "lifted", motion_finished(io, arm, "at_height"), stiffen);
    a->edge("stop", "halted", Guard::after("stopped", 0.1));
    a->invariant("move", within_time("timeout", p.real("timeout_s")));
    a->halt_path("move", "stop");
    a->initial("move");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet().set("height_m", 0.015); };
  return d;
}

}  // namespace bimanip::skill::library
