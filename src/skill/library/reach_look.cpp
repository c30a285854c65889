#include "reach_look.hpp"

#include <fmt/format.h>

#include "bimanip/robot/straight_line_ik.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {
namespace {

// Whether the hand can go straight from where it is to `T_world_goal` with every joint at least
// 0.05 rad inside its limits (IK along the line, each step near the last: no branch change). A
// joint at its limit stops the arm with a jolt the wrist reads as a 16 N contact (arm2's joint 3
// at a look pose on seed 11).
bool line_in_reach(CellIo& io, Arm arm, const Eigen::Isometry3d& T_world_goal) {
  constexpr double kMargin = 0.05;  // rad
  const robot::ArmKinematics& kin = io.controller(arm).kinematics();
  const effector::JointVector q = io.hardware().read(arm).joints.position;
  const auto line = robot::straight_line_ik(kin, io.T_world_base(arm),
                                            io.T_world_base(arm) * kin.T_base_tool(q), T_world_goal,
                                            q, 10, true, 0.35);
  if (!line) return false;
  for (const effector::JointVector& p : *line)
    for (int j = 0; j < effector::kArmDof; ++j) {
      const robot::JointModel& jm = kin.model().joints[static_cast<std::size_t>(j)];
      if (p[j] < jm.lower_rad + kMargin || p[j] > jm.upper_rad - kMargin) return false;
    }
  return true;
}

}  // namespace

ReachLook::ReachLook(CellIo& io, Arm arm, skill::Signal<Eigen::Isometry3d> goal,
                     const Eigen::Isometry3d& cube_planned, std::optional<CubeHolder> holder,
                     double back_m, const control::CartesianLimits& limits)
    : io_(&io), arm_(arm), goal_(goal), cube_planned_(cube_planned), holder_(holder),
      back_m_(back_m), limits_(limits) {
  const robot::ArmModel& am = io.cell().arms[effector::index(arm)];
  const Eigen::Vector3d cam = (am.T_flange_tool.inverse() * am.T_flange_camera).translation();
  const Eigen::Vector3d side(-cam.x(), -cam.y(), 0.0);  // puts the camera on the axis
  for (const auto& [sideways, further] :
       {std::pair{1.0, 0.0}, {1.0, 0.05}, {0.5, 0.05}, {0.5, 0.10}, {0.0, 0.12}})
    offsets_.push_back(sideways * side + Eigen::Vector3d(0, 0, -back_m - further));
  const std::string prefix(effector::name(arm));
  auto& sp = *io.space();
  expected_ = sp.declare<Eigen::Isometry3d>(
      prefix + "/reach/cube_expected", "", SignalOrigin::Internal,
      "where the cube is expected: the holder's measured pose and grip, or the plan's");
  index_ = sp.declare<double>(prefix + "/reach/look_pose", "", SignalOrigin::Internal,
                              "the look pose in use (-1: none reachable)");
  next_ = sp.declare<double>(prefix + "/reach/next_look_pose", "", SignalOrigin::Internal,
                             "the next reachable look pose after a miss (-1: none)");
  sighted_ = sp.declare<bool>(prefix + "/reach/sighted", "", SignalOrigin::Internal,
                              "the eye camera found the cube near where expected");
  shift_m_ = sp.declare<double>(prefix + "/reach/goal_shift_m", "m", SignalOrigin::Internal,
                                "how far the sighting moved the goal");
  tilt_rad_ = sp.declare<double>(prefix + "/reach/seen_tilt_rad", "rad", SignalOrigin::Internal,
                                 "the sighted cube's rotation from the expected one");
}

std::vector<skill::SignalRef> ReachLook::start_writes() const { return {goal_, expected_, index_}; }

Eigen::Isometry3d ReachLook::start(skill::State& x, const Eigen::Isometry3d& planned_goal) const {
  const Eigen::Isometry3d expected =
      holder_ ? x.get(io_->signals(holder_->arm).tool_pose) * holder_->T_tool_cube : cube_planned_;
  x.set(expected_, expected);
  const Eigen::Isometry3d goal = expected * cube_planned_.inverse() * planned_goal;
  const int i = reachable_from(goal, 0);
  x.set(index_, static_cast<double>(i));
  x.set(goal_, i >= 0 ? goal : unsighted(goal));
  return i >= 0 ? pose(goal, i) : x.get(goal_) * Eigen::Translation3d(0, 0, -back_m_);
}

std::optional<Arm> ReachLook::expected_by() const {
  return holder_ ? std::optional<Arm>(holder_->arm) : io_->placed_in_frame_of();
}

Eigen::Isometry3d ReachLook::unsighted(const Eigen::Isometry3d& T_world_goal) const {
  const std::optional<Arm> by = expected_by();
  if (!by || *by == arm_) return T_world_goal;
  const auto& relative = io_->relative_offset(arm_);
  const auto& mine = io_->frame_offset(arm_);
  const auto& theirs = io_->frame_offset(*by);
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // nothing measured yet
  if (relative)
    shift = *relative;
  else if (mine && theirs)
    shift = *mine - *theirs;
  return Eigen::Translation3d(shift) * T_world_goal;
}

Eigen::Isometry3d ReachLook::pose(const Eigen::Isometry3d& T_world_goal, int i) const {
  return T_world_goal * Eigen::Translation3d(offsets_[static_cast<std::size_t>(i)]);
}

int ReachLook::reachable_from(const Eigen::Isometry3d& T_world_goal, int from) const {
  for (int i = std::max(from, 0); i < static_cast<int>(offsets_.size()); ++i)
    if (line_in_reach(*io_, arm_, pose(T_world_goal, i))) return i;
  return -1;
}

void ReachLook::capture(skill::State& x) const {
  CellIo& io = *io_;
  if (!io.localizer()) throw std::logic_error("reach: look needs the cell's cube localizer");
  const std::string camera = std::string(effector::name(arm_)) + "_eye";
  effector::CameraInfo info;
  const effector::Image img = io.capture(camera, &info);
  const Eigen::Isometry3d expected = x.get(expected_);
  const auto seen = io.localizer()->locate(img, info, expected);
  x.set(sighted_, seen.has_value());
  if (!seen) {
    const int next = reachable_from(x.get(goal_), static_cast<int>(x.get(index_)) + 1);
    x.set(next_, static_cast<double>(next));
    if (next < 0) x.set(goal_, unsighted(x.get(goal_)));
    return;
  }
  // The goal moves with the cube's centre only: one face seen face-on gives the centre to about
  // a millimetre but its tilt only to about two degrees, no better than the half degree a base
  // error turns the hand (the tilt is reported).
  const Eigen::Vector3d shift = seen->T_world_cube.translation() - expected.translation();
  x.set(goal_, Eigen::Translation3d(shift) * x.get(goal_));
  // Expected where the localize camera saw it, the shift is this hand's frame offset; where the
  // other hand's kinematics put it, this hand's offset from that hand's.
  const std::optional<Arm> by = expected_by();
  if (!by) io.set_frame_offset(arm_, shift);
  if (by && *by != arm_) {
    io.set_relative_offset(arm_, shift);
    if (!io.frame_offset(arm_) && io.frame_offset(*by))
      io.set_frame_offset(arm_, shift + *io.frame_offset(*by));
  }
  x.set(shift_m_, shift.norm());
  x.set(tilt_rad_,
        Eigen::AngleAxisd(expected.linear().transpose() * seen->T_world_cube.linear()).angle());
}

void ReachLook::add_modes(Automaton& a, const std::string& after, const skill::Guard& contact,
                          const skill::Reset& stop) const {
  a.mode("look", "sight the cube with the eye camera; the goal follows it")
      .mode("next_look", "position-controlled move to the next look pose")
      .mode("align", "position-controlled move to the (sighted) goal's pre-approach pose");
  const ReachLook self = *this;
  a.flow("look",
         {fmt::format("capture '{}_eye' once on entry; found, the goal moves by seen - expected "
                      "centre; else next_look_pose := the next reachable look pose (none: the "
                      "goal moves by the hands' last sighted frame offsets)",
                      effector::name(arm_)),
          {sighted_, shift_m_, tilt_rad_, goal_, next_},
          [self](skill::FlowContext& c) {
            if (c.entered) self.capture(c.x);
          }});
  a.flow("next_look", {"Cartesian trajectory to look pose next_look_pose, all axes position",
                       {index_},
                       [self](skill::FlowContext& c) {
                         if (!c.entered) return;
                         const int i = static_cast<int>(c.x.get(self.next_));
                         c.x.set(self.index_, static_cast<double>(i));
                         self.io_->move_tool_world(self.arm_, self.pose(c.x.get(self.goal_), i),
                                                   self.limits_);
                       }});
  a.flow("align", {fmt::format("Cartesian trajectory to goal * Tz(-{:g} m), all axes position",
                               back_m_),
                   {},
                   [self](skill::FlowContext& c) {
                     if (!c.entered) return;
                     const Eigen::Isometry3d pre =
                         c.x.get(self.goal_) * Eigen::Translation3d(0, 0, -self.back_m_);
                     self.io_->move_tool_world(self.arm_, pre, self.limits_);
                   }});
  const Guard captured = Guard::after("captured", 1e-6);
  const Guard another = Guard::above("another_look_pose", next_, -0.5);
  // Reads the correction too, so that the edge's report shows what the camera measured.
  const skill::Signal<bool> sighted = sighted_;
  const Guard found = Guard::custom(
      "sighted", fmt::format("{} (moving the goal by {})", sighted_.name(), shift_m_.name()),
      {sighted_, shift_m_, tilt_rad_},
      [sighted](const skill::GuardContext& c) { return c.x.get(sighted); });
  a.edge("look", "align", (captured && found).named("sighted"));
  a.edge("look", "next_look",
         (captured && Guard::is_false("unseen", sighted_) && another).named("look_again"));
  // Not found from any look pose in reach: the goal has moved by the hands' frame offsets.
  a.edge("look", "align", (captured && Guard::is_false("unseen", sighted_)).named("not_sighted"));
  a.edge("next_look", "look", motion_finished(*io_, arm_, "at_look_pose"));
  for (const char* m : {"next_look", "align"})
    a.edge(m, "unexpected_contact", contact.named("unexpected_contact"), stop);
  a.edge("align", after, motion_finished(*io_, arm_, "at_pre_approach"));
}

}  // namespace bimanip::skill::library
