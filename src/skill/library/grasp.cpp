// Grasp: preshape the jaws, optionally insert them to the grasp type's depth (f1: one layer,
// f2: two), close them with a grip-force set-point, let the grip settle and optionally lift to
// test it. Failure edges: no object between the jaws, lost contact and slip
// (from the tactile pads and the wrist F/T).
#include <fmt/format.h>

#include "bimanip/skill/library/grasp_insertion.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

using skill::Guard;
using skill::ModeKind;

SkillDefinition grasp_skill() {
  SkillDefinition d;
  d.name = "grasp";
  d.description =
      "close the jaws on the object with a grip force, settle, optionally lift to check";
  d.schema = [] {
    ParameterSchema s("grasp");
    s.real("grip_force_n", "N", 30.0, 1.0, 200.0, "grip force set-point (gripper force limit)")
        .real("preshape_width_m", "m", 0.09, 0.0, 1.0, "jaw opening before closing")
        .real("settle_s", "s", 0.3, 0.0, 5.0, "time the grip must hold before the grasp counts")
        .real("settled_force_ratio", "", 0.0, 0.0, 1.0,
              "the grip holds once the pads press with this fraction of grip_force_n too (after "
              "settle_s; 0: settle_s alone)")
        .real("object_width_m", "m", 0.0, 0.0, 1.0,
              "width the jaws will close on: they close fast down to it plus close_margin_m, "
              "then gently (0: unknown, gently all the way)")
        .real("close_margin_m", "m", 0.005, 0.001, 0.05,
              "how far above the object's width the gentle close begins")
        .real("lift_m", "m", 0.0, 0.0, 0.2, "lift to test the grasp (0: no lift)")
        .real("slip_ratio", "", 0.8, 0.05, 1.0,
              "tangential load over friction capacity that means slip")
        .boolean("compliant", false,
                 "close compliant in x, y, z and about the approach axis (the object is held "
                 "elsewhere): a hand whose frame is off would otherwise twist the layer it closes "
                 "on past its lock's break-away")
        .choice("grasp_type", {"f1", "f2"}, std::string("f1"),
                "layers the jaws immobilise: f1 one, f2 two (sets the insertion depth)")
        .boolean("insert", false,
                 "start with the jaw tips at the face and advance them to the grasp type's depth")
        .real("clearance_m", "m", robot::kLayerClearanceM, 0.0, 0.01,
              "insertion stops this short of the next layer")
        .real("insert_speed_mps", "m/s", 0.05, 0.005, 0.5, "the insertion's top speed")
        .real("insert_acceleration_mps2", "m/s^2", 0.2, 0.02, 5.0, "the insertion's acceleration")
        .real("timeout_s", "s", 3.0, 0.05, 60.0, "longest time in each mode");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    const auto& gm = io.cell().arms[index(arm)].gripper;
    const double preshape = p.real("preshape_width_m");
    check_jaw_width(gm, "grasp", "preshape_width_m", preshape);
    const double force = p.real("grip_force_n");
    const double fast_until =
        p.real("object_width_m") > 0 ? p.real("object_width_m") + p.real("close_margin_m") : 0.0;
    if (force > gm.max_force_n) {
      throw skill::ParameterError(
          fmt::format("grasp: parameter 'grip_force_n' = {:g} N exceeds {}'s gripper limit {:g} N",
                      force, effector::name(arm), gm.max_force_n));
    }
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const double lift = p.real("lift_m");
    const control::CartesianLimits insert_limits{p.real("insert_speed_mps"),
                                                 p.real("insert_acceleration_mps2"), 0.5, 1.0};
    const bool compliant = p.boolean("compliant");
    const double insertion =
        p.boolean("insert") ? grasp_insertion_m(robot::parse_grasp_type(p.choice("grasp_type")),
                                                io.cell().cube_size_m, gm, p.real("clearance_m"))
                            : 0.0;
    const control::AxisSettings axes =
        compliant ? control::compliant_turn(0.0) : control::all_position();
    auto a = std::make_shared<Automaton>(fmt::format("{}.grasp", prefix), io.space(),
                                         "grasp the object");
    a->mode("preshape", "open the jaws to the preshape width");
    if (insertion > 0) a->mode("insert", "advance the jaws along the approach to the layer depth");
    a->mode("close", "close with the grip-force set-point")
        .mode("squeeze", "both pads pressing: let the grip settle");
    if (lift > 0) a->mode("lift", "lift the object to test the grasp");
    a->mode("let_go", "halting: open the jaws")
        .terminal("held", ModeKind::Success)
        .terminal("no_object", ModeKind::Failure)
        .terminal("lost_contact", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    if (lift > 0) a->terminal("slip", ModeKind::Failure);  // slip shows under load, while lifting
    CellIo* iop = &io;
    a->flow("preshape",
            {fmt::format("gripper width -> {:g} m", preshape), {}, [=](skill::FlowContext& c) {
               if (c.entered) iop->controller(arm).gripper().open(preshape);
             }});
    a->flow("close", {fmt::format("gripper close at {:g} N, arm {}", force,
                                  compliant ? "compliant in x y z and Tz" : "holds"),
                      {},
                      [=](skill::FlowContext& c) {
                        if (!c.entered) return;
                        iop->controller(arm).gripper().close(force, fast_until);
                        iop->controller(arm).hold();
                        iop->controller(arm).set_axes(axes);
                      }});
    if (insertion > 0) {
      a->flow("insert", {fmt::format("Cartesian move {:g} m along +z of the tool ({})", insertion,
                                     p.choice("grasp_type")),
                         {},
                         [=](skill::FlowContext& c) {
                           if (!c.entered) return;
                           iop->controller(arm).hold();
                           const Eigen::Isometry3d T =
                               iop->cell().T_world_base[index(arm)] *
                               iop->controller(arm).T_base_tool_commanded() *
                               Eigen::Translation3d(0, 0, insertion);
                           // Position-controlled even for a compliant grasp: the open jaws touch
                           // nothing yet, and a zero-force axis would not move at all.
                           iop->move_tool_world(arm, T, insert_limits);
                         }});
    }
    if (lift > 0) {
      a->flow("lift",
              {fmt::format("Cartesian move up {:g} m", lift), {}, [=](skill::FlowContext& c) {
                 if (!c.entered) return;
                 Eigen::Isometry3d T = iop->cell().T_world_base[index(arm)] *
                                       iop->controller(arm).T_base_tool_commanded();
                 T.translation().z() += lift;
                 iop->move_tool_world(arm, T, {0.05, 0.1, 0.5, 1.0});
               }});
    }
    a->flow("let_go",
            {fmt::format("gripper width -> {:g} m", preshape), {}, [=](skill::FlowContext& c) {
               if (c.entered) iop->controller(arm).gripper().open(preshape);
             }});
    const Guard both = Guard::is_true("both_contacts", s.both_contacts);
    const Guard lost = Guard::is_false("lost_contact", s.both_contacts);
    const Guard slip = Guard::above("slip", s.slip_ratio, p.real("slip_ratio"));
    const Guard opened = Guard::above("opened", s.width, preshape - 0.001);
    if (insertion > 0) {
      a->edge("preshape", "insert", opened);
      a->edge("insert", "close", motion_finished(io, arm, "inserted"));
    } else {
      a->edge("preshape", "close", opened);
    }
    a->edge("close", "squeeze",
            (both && Guard::above("pressing", s.normal_force, 0.8 * force)).named("gripped"));
    a->edge("close", "no_object",
            (Guard::below("closed", s.width, gm.min_width_m + 0.0005) &&
             Guard::is_false("no_pad", s.any_contact))
                .named("nothing_between_jaws"));
    a->edge("squeeze", "lost_contact", lost);
    // Held: the arm stiffens where the grip has settled it. A compliant hand closed the chain
    // without loading it; left compliant, it would drift under the object's weight once the other
    // hand lets go.
    const double settled_ratio = p.real("settled_force_ratio");
    Guard settled = Guard::after("settled", p.real("settle_s"));
    if (settled_ratio > 0)
      settled = (settled && Guard::above("pressing_fully", s.normal_force, settled_ratio * force))
                    .named("settled");
    a->edge("squeeze", lift > 0 ? "lift" : "held", settled,
            hold_reset(io, arm, "hold: all axes position where the grip settled"));
    if (lift > 0) {
      a->edge("lift", "lost_contact", lost);
      a->edge("lift", "slip", slip);
      a->edge("lift", "held", motion_finished(io, arm, "lifted"));
    }
    a->edge("let_go", "halted", opened.named("let_go"));
    const double timeout = p.real("timeout_s");
    for (const char* m : {"preshape", "close", "let_go"})
      a->invariant(m, within_time("in_time", timeout));
    // Waiting on the pads' force, the squeeze could wait for ever on a gripper that never gets
    // there.
    if (settled_ratio > 0) a->invariant("squeeze", within_time("in_time", timeout));
    if (insertion > 0) {
      a->invariant("insert", within_time("in_time", timeout));
      a->halt_path("insert", "let_go");
    }
    if (lift > 0) a->invariant("lift", within_time("in_time", timeout));
    for (const char* m : {"close", "squeeze"}) a->halt_path(m, "let_go");
    if (lift > 0) a->halt_path("lift", "let_go");
    a->initial("preshape");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) { return ParameterSet().set("lift_m", 0.02); };
  return d;
}

}  // namespace bimanip::skill::library
