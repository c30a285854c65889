// Move: a joint-space motion of one arm through the plan's via-points (a transit, a carry of the
// held cube, a viewing pose). It arrives when the measured tool pose is at the last point's; an
// unexpected contact (the wrist force over its threshold) or, when it holds the object, a pad
// losing contact ends it as a failure.
#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"
#include "jaw_setting.hpp"
#include "joint_path.hpp"

namespace bimanip::skill::library {
namespace {

// The path with every via-point's tool moved by `shift_m` (world), each solved nearest the
// point it replaces; the path as given if some point has no solution (it stays feasible).
skill::ConfigPath shifted(CellIo& io, Arm arm, const skill::ConfigPath& path,
                          const Eigen::Vector3d& shift_m) {
  const robot::ArmKinematics& kin = io.controller(arm).kinematics();
  const Eigen::Isometry3d& T_world_base = io.T_world_base(arm);
  skill::ConfigPath out;
  for (const Eigen::VectorXd& q : path) {
    const effector::JointVector qj = q;
    const Eigen::Isometry3d T =
        T_world_base.inverse() * Eigen::Translation3d(shift_m) * T_world_base * kin.T_base_tool(qj);
    const std::optional<effector::JointVector> moved = kin.inverse_nearest(T, qj);
    if (!moved) return path;
    out.push_back(*moved);
  }
  return out;
}

}  // namespace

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
        .boolean(
            "frame_corrected", false,
            "holding: every via-point's tool moves by this hand's frame offset "
            "(CellIo::frame_offset, as its eye camera measured it; none yet: unchanged), so that "
            "the object goes where the plan has it in the localize camera's frame, not the "
            "hand's (a put-down lands on its support; unchanged if a point has no IK)")
        .real("min_frame_shift_m", "m", 0.004, 0.0, 0.05,
              "frame_corrected: a smaller offset is not applied. A sighting's own error is 1-2 "
              "mm (more with a hand-eye error, which no carry should follow); a put-down "
              "off its post by less stands (the 57 mm cube on the 16 mm post tips at 8 mm)")
        .real("max_force_n", "N", 499.0, 0.5, 500.0, "wrist force that means an unexpected contact")
        .real("position_tolerance_m", "m", 0.002, 1e-5, 0.05, "arrival: tool position error")
        .real("angle_tolerance_rad", "rad", 0.02, 1e-5, 0.5, "arrival: tool rotation error")
        .real("timeout_s", "s", 20.0, 0.1, 300.0, "longest time in each mode");
    return s;
  };
  d.build = [schema = d.schema](CellIo& io, Arm arm, const ParameterSet& given) {
    const ParameterSet p = schema().validate(given);
    if (p.path("path").empty()) throw skill::ParameterError("move: parameter 'path' has no points");
    const double width = p.real("jaw_width_m");
    if (width >= 0)
      check_jaw_width(io.cell().arms[index(arm)].gripper, "move", "jaw_width_m", width);
    const ArmSignals& s = io.signals(arm);
    const std::string prefix(effector::name(arm));
    const std::optional<Eigen::Vector3d>& offset = io.frame_offset(arm);
    const bool correct =
        p.boolean("frame_corrected") && offset && offset->norm() >= p.real("min_frame_shift_m");
    const skill::ConfigPath points =
        correct ? shifted(io, arm, p.path("path"), *offset) : p.path("path");
    // A placing carry comes straight down its last segment onto the support.
    const JointPath path(
        io, arm, points,
        io.space()->declare<double>(prefix + "/move/point", "", SignalOrigin::Internal,
                                    "the via-point of Move the arm is heading for"),
        p.boolean("place"));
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
    a->flow("stop", hold_flow(io, arm));
    // Where a carry leaves the cube, in whose frame: the localize camera's when corrected. Made
    // in the resets (the flag and the arm captured): g++ 12 warns on a captured optional<Arm>.
    const auto placed_in = [correct, arm] {
      return correct ? std::nullopt : std::optional<Arm>(arm);
    };
    if (place) {
      // Landing on the support is the contact this segment expects; it ends the motion where it
      // is, instead of pressing the object into the support to the planned pose.
      a->edge("move", "placed",
              (path.on_last_segment("placing") &&
               Guard::above("landed", s.force_norm, p.real("place_force_n")))
                  .named("landed"),
              skill::Reset{"hold where it landed", {}, [iop, arm, placed_in](skill::State&) {
                             iop->controller(arm).hold();
                             iop->set_placed_in_frame_of(placed_in());
                           }});
    }
    a->edge("move", "unexpected_contact",
            Guard::above("unexpected_contact", s.force_norm, p.real("max_force_n")));
    if (p.boolean("holding"))
      a->edge("move", "dropped", Guard::is_false("grip_kept", s.both_contacts));
    std::optional<skill::Reset> arrive;
    if (place)
      arrive = skill::Reset{
          "the cube stands in the carrier's frame, or the camera's if corrected",
          {},
          [iop, placed_in](skill::State&) { iop->set_placed_in_frame_of(placed_in()); }};
    a->edge(
        "move", "arrived",
        path.arrived("at_goal", {p.real("position_tolerance_m"), p.real("angle_tolerance_rad")}),
        arrive);
    a->edge("stop", "halted", Guard::after("stopped", 0.1));
    a->invariant("move", within_time("timeout", p.real("timeout_s")));
    a->halt_path("move", "stop");
    a->initial(width >= 0 ? "jaws" : "move");
    return a;
  };
  d.example = [](const robot::CellModel&, Arm) {
    return ParameterSet().set("path", skill::ConfigPath{Eigen::VectorXd::Zero(effector::kArmDof)});
  };
  return d;
}

}  // namespace bimanip::skill::library
