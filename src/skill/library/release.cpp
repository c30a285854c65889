// Release: the opposite of Grasp. Open the jaws (compliant, so letting go does not yank the
// object; fast where the other hand holds it), then retreat along the approach axis, then leave
// through the plan's joint via-points if any (out of the other arm's way). Failure edges: the
// object is still attached (a pad touches when the jaws should be open; the wrist is loaded while
// retreating), unexpected contact on the way out.
#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"
#include "joint_path.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;
using skill::SignalOrigin;

SkillDefinition release_skill() {
  SkillDefinition d;
  d.name = "release";
  d.description = "open the jaws, then retreat along the approach axis";
  d.schema = [] {
    ParameterSchema s("release");
    s.real("open_width_m", "m", 0.09, 0.0, 1.0, "jaw opening")
        .real("retreat_m", "m", 0.08, 0.0, 0.5, "retreat along -approach after opening")
        .real("retreat_speed_mps", "m/s", 0.1, 0.01, 1.0, "the retreat's top speed")
        .real("retreat_acceleration_mps2", "m/s^2", 0.5, 0.05, 5.0, "the retreat's acceleration")
        .boolean("open_fast", false,
                 "open at the gripper's fast speed: for an object the other hand holds (one "
                 "resting on a support was knocked off its post)")
        .real("open_timeout_s", "s", 2.0, 0.05, 30.0, "time for the jaws to let go")
        .real("attached_force_n", "N", 5.0, 0.5, 200.0,
              "wrist force during the retreat that means dragging")
        .real("timeout_s", "s", 10.0, 0.1, 120.0, "longest retreat");
    s.path("path", "rad", effector::kArmDof, skill::ConfigPath{},
           "joint via-points after the retreat (out of the way); may be empty")
        .real("max_force_n", "N", 15.0, 0.5, 500.0,
              "wrist force on the way out that means an unexpected contact");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    const auto& gm = io.cell().arms[index(arm)].gripper;
    const double width = p.real("open_width_m");
    const bool fast = p.boolean("open_fast");
    check_jaw_width(gm, "release", "open_width_m", width);
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const double retreat = p.real("retreat_m");
    const control::CartesianLimits retreat_limits{p.real("retreat_speed_mps"),
                                                  p.real("retreat_acceleration_mps2"), 0.5, 1.0};
    const JointPath leave(
        io, arm, p.path("path"),
        io.space()->declare<double>(prefix + "/release/point", "", SignalOrigin::Internal,
                                    "the way-out via-point the arm is heading for"));
    auto a = std::make_shared<Automaton>(fmt::format("{}.release", prefix), io.space(),
                                         "release the object");
    a->mode("open", "open the jaws, compliant in x y z")
        .mode("retreat", "move back along the approach axis")
        .terminal("released", ModeKind::Success)
        .terminal("still_attached", ModeKind::Failure);
    if (!leave.empty()) {
      a->mode("leave", "joint motions through the via-points")
          .terminal("unexpected_contact", ModeKind::Failure);
    }
    CellIo* iop = &io;
    a->flow("open", {fmt::format("gripper width -> {:g} m{}; admittance Fx = Fy = Fz = 0", width,
                                 fast ? ", fast" : ""),
                     {},
                     [=](skill::FlowContext& c) {
                       if (!c.entered) return;
                       iop->controller(arm).gripper().open(width, fast);
                       iop->controller(arm).hold();
                       iop->controller(arm).set_axes(control::compliant_translation());
                     }});
    a->flow("retreat", {fmt::format("Cartesian move {:g} m back along -z of the tool", retreat),
                        {},
                        [=](skill::FlowContext& c) {
                          if (!c.entered) return;
                          iop->controller(arm).hold();
                          const Eigen::Isometry3d T = iop->cell().T_world_base[index(arm)] *
                                                      iop->controller(arm).T_base_tool_commanded() *
                                                      Eigen::Translation3d(0, 0, -retreat);
                          iop->move_tool_world(arm, T, retreat_limits);
                        }});
    a->edge("open", "retreat",
            (Guard::above("opened", s.width, width - 0.002) &&
             Guard::is_false("pads_free", s.any_contact))
                .named("let_go"),
            hold_reset(io, arm));
    a->edge("open", "still_attached",
            (Guard::after("open_timeout", p.real("open_timeout_s")) &&
             Guard::is_true("pad_contact", s.any_contact))
                .named("still_attached"));
    a->edge("retreat", leave.empty() ? "released" : "leave", motion_finished(io, arm, "retreated"));
    if (!leave.empty()) {
      a->flow("leave", leave.flow());
      a->edge("leave", "unexpected_contact",
              Guard::above("unexpected_contact", s.force_norm, p.real("max_force_n")));
      a->edge("leave", "released", leave.arrived("out_of_the_way", {}));
      a->invariant("leave", within_time("in_time", p.real("timeout_s")));
    }
    a->invariant("open", within_time("in_time", p.real("open_timeout_s") + 0.5));
    a->invariant("retreat", within_time("in_time", p.real("timeout_s")));
    a->invariant("retreat", Guard::below("not_dragging", s.force_norm, p.real("attached_force_n")));
    a->initial("open");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet(); };
  return d;
}

}  // namespace bimanip::skill::library
