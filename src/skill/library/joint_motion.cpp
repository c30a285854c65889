// Joint motion and jaw actions (see joint_motion.hpp). Their failures are edges to a failure
// mode, so a report names the guard that fired (timeout, unexpected_contact, no_object, ...).
#include "bimanip/skill/library/joint_motion.hpp"

#include <fmt/format.h>

namespace bimanip::skill::library {

using skill::Automaton;
using skill::Guard;
using skill::ModeKind;

std::shared_ptr<Automaton> joint_motion(CellIo& io, Arm arm, const effector::JointVector& goal,
                                        double timeout_s, double max_force_n,
                                        const std::string& name) {
  const std::string prefix(effector::name(arm));
  auto a = std::make_shared<Automaton>(fmt::format("{}.{}", prefix, name), io.space(),
                                       "joint-space motion to the plan's joint goal");
  a->mode("move", "synchronized trapezoidal joint profiles to the goal")
      .terminal("arrived", ModeKind::Success)
      .terminal("failed", ModeKind::Failure);
  CellIo* iop = &io;
  std::string law = "q ->";
  for (int i = 0; i < effector::kArmDof; ++i) law += fmt::format(" {:.3f}", goal[i]);
  a->flow("move", {law, {}, [=](skill::FlowContext& c) {
                     if (c.entered) iop->controller(arm).move_joints(goal);
                   }});
  a->edge("move", "arrived", motion_finished(io, arm, "at_goal"));
  a->edge("move", "failed", Guard::after("timeout", timeout_s));
  if (max_force_n > 0)
    a->edge("move", "failed",
            Guard::above("unexpected_contact", io.signals(arm).force_norm, max_force_n));
  a->initial("move");
  return a;
}

std::shared_ptr<Automaton> close_jaws(CellIo& io, Arm arm, double grip_force_n,
                                      double min_pad_force_n, double timeout_s) {
  const ArmSignals& s = io.signals(arm);
  const std::string prefix(effector::name(arm));
  auto a = std::make_shared<Automaton>(fmt::format("{}.close", prefix), io.space(),
                                       "close the jaws on the cube with a grip force");
  a->mode("close", "width reference to the minimum at the force limit")
      .terminal("holding", ModeKind::Success)
      .terminal("no_object", ModeKind::Failure);
  CellIo* iop = &io;
  a->flow("close",
          {fmt::format("grip force -> {:g} N", grip_force_n), {}, [=](skill::FlowContext& c) {
             if (c.entered) iop->controller(arm).gripper().close(grip_force_n);
           }});
  const double min_width = io.cell().arms[index(arm)].gripper.min_width_m;
  a->edge("close", "holding",
          (Guard::is_true("both_pads", s.both_contacts) &&
           Guard::above("squeezed", s.normal_force, min_pad_force_n))
              .named("gripped"));
  a->edge("close", "no_object",
          Guard::below("closed_on_nothing", s.width, min_width + 0.001).named("no_object"));
  a->invariant("close", within_time("in_time", timeout_s));
  a->initial("close");
  return a;
}

std::shared_ptr<Automaton> open_jaws(CellIo& io, Arm arm, double width_m, double timeout_s) {
  const ArmSignals& s = io.signals(arm);
  const std::string prefix(effector::name(arm));
  auto a = std::make_shared<Automaton>(fmt::format("{}.open", prefix), io.space(), "open the jaws");
  a->mode("open", "width reference to the opening")
      .terminal("opened", ModeKind::Success)
      .terminal("still_attached", ModeKind::Failure);
  CellIo* iop = &io;
  a->flow("open", {fmt::format("gripper width -> {:g} m", width_m), {}, [=](skill::FlowContext& c) {
                     if (c.entered) iop->controller(arm).gripper().open(width_m);
                   }});
  a->edge("open", "opened",
          (Guard::above("opened", s.width, width_m - 0.003) &&
           Guard::below("not_wider", s.width, width_m + 0.003) &&
           Guard::is_false("pads_free", s.any_contact))
              .named("let_go"));
  a->edge("open", "still_attached",
          (Guard::after("open_timeout", timeout_s) && Guard::is_true("pad_contact", s.any_contact))
              .named("still_attached"));
  a->invariant("open", within_time("in_time", timeout_s + 0.1));
  a->initial("open");
  return a;
}

}  // namespace bimanip::skill::library
