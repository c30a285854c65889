// Move: a joint-space motion of one arm through the plan's via-points (a transit, a carry of the
// held cube, a viewing pose). It arrives when the measured tool pose is at the last point's; an
// unexpected contact (the wrist force over its threshold) or, when it holds the object, a pad
// losing contact ends it as a failure.
#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"
#include "jaw_setting.hpp"
#include "joint_path.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

SkillDefinition move_skill() {
  SkillDefinition d;
  d.name = "move";
  d.description = "joint-space motion through via-points, guarded by the wrist force";
  d.schema = [] {
    ParameterSchema s("move");
    s.path("path", "rad", effector::kArmDof, std::nullopt,
           "joint configurations visited in order; the last is the goal")
        .real("jaw_width_m", "m", -1.0, -1.0, 1.0,
              "set the jaws to this width before moving (negative: leave them)")
        .boolean("holding", false, "the jaws hold the object: a pad losing contact is a failure")
        .boolean("place", false,
                 "the last point puts the held object down on a support: on the way there, a "
                 "wrist force over place_force_n means it has landed (stop, success)")
        .real("place_force_n", "N", 6.0, 0.5, 100.0, "the force that means the object landed")
        .real("max_force_n", "N", 499.0, 0.5, 500.0, "wrist force that means an unexpected contact")
        .real("position_tolerance_m", "m", 0.002, 1e-5, 0.05, "arrival: tool position error")
        .real("angle_tolerance_rad", "rad", 0.02, 1e-5, 0.5, "arrival: tool rotation error")
        .real("timeout_s", "s", 20.0, 0.1, 300.0, "longest time in each mode");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    if (p.path("path").empty())
      throw skill::ParameterError("move: parameter 'path' has no points");
    const double width = p.real("jaw_width_m");
    if (width >= 0) check_jaw_width(io.cell().arms[index(arm)].gripper, "move", "jaw_width_m", width);
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const JointPath path(io, arm, p.path("path"),
                         io.space()->declare<double>(prefix + "/move/point", "",
                                                     SignalOrigin::Internal,
                                                     "via-points of Move commanded so far"));
    auto a = std::make_shared<Automaton>(fmt::format("{}.move", prefix), io.space(),
                                         "joint-space motion through via-points");
    if (width >= 0) a->mode("jaws", "set the jaw width");
    a->mode("move", "synchronized trapezoidal joint profiles through the via-points")
        .mode("stop", "halting: hold where the command is")
        .terminal("arrived", ModeKind::Success)
        .terminal("unexpected_contact", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    if (p.boolean("holding")) a->terminal("dropped", ModeKind::Failure);
    const bool place = p.boolean("place");
    if (place) a->terminal("placed", ModeKind::Success);
    CellIo* iop = &io;
    if (width >= 0) {
      add_jaw_setting(*a, io, arm, "jaws", width, "move",
                      (Guard::above("wide_enough", s.width, width - 0.003) &&
                       Guard::below("narrow_enough", s.width, width + 0.003))
                          .named("jaws_set"),
                      "stop");
    }
    a->flow("move", path.flow());
    a->flow("stop", {"hold", {}, [=](skill::FlowContext& c) {
                       if (c.entered) iop->controller(arm).hold();
                     }});
    if (place) {
      // Landing on the support is the contact this segment expects; it ends the motion where it
      // is, instead of pressing the object into the support to the planned pose.
      a->edge("move", "placed",
              (path.on_last_segment("placing") &&
               Guard::above("landed", s.force_norm, p.real("place_force_n")))
                  .named("landed"),
              skill::Reset{"hold where it landed", {},
                           [iop, arm](skill::State&) { iop->controller(arm).hold(); }});
    }
    a->edge("move", "unexpected_contact",
            Guard::above("unexpected_contact", s.force_norm, p.real("max_force_n")));
    if (p.boolean("holding")) a->edge("move", "dropped", Guard::is_false("grip_kept", s.both_contacts));
    a->edge("move", "arrived",
            path.arrived("at_goal", {p.real("position_tolerance_m"), p.real("angle_tolerance_rad")}));
    a->edge("stop", "halted", Guard::after("stopped", 0.1));
    a->invariant("move", within_time("timeout", p.real("timeout_s")));
    a->halt_path("move", "stop");
    a->initial(width >= 0 ? "jaws" : "move");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) {
    return ParameterSet().set(
        "path", skill::ConfigPath{Eigen::VectorXd::Zero(effector::kArmDof)});
  };
  return d;
}

}  // namespace bimanip::skill::library
