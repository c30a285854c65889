#include "reach_look.hpp"

#include <fmt/format.h>

#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/straight_line_ik.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {
namespace {

// Whether the hand can go straight from where it is to `T_world_goal`, well inside its limits.
bool line_in_reach(CellIo& io, Arm arm, const Eigen::Isometry3d& T_world_goal) {
  return robot::straight_line_in_reach(io.controller(arm).kinematics(), io.T_world_base(arm),
                                       io.hardware().read(arm).joints.position, T_world_goal)
      .has_value();
}

}  // namespace

ReachLook::ReachLook(CellIo& io, Arm arm, skill::Signal<Eigen::Isometry3d> goal,
                     const Eigen::Isometry3d& cube_planned, std::optional<CubeHolder> holder,
                     double back_m, double approach_m, const control::CartesianLimits& limits,
                     ServoSettings servo)
    : io_(&io),
      arm_(arm),
      goal_(goal),
      cube_planned_(cube_planned),
      holder_(holder),
      back_m_(back_m),
      approach_m_(approach_m),
      limits_(limits),
      servo_(servo) {
  const Eigen::Vector3d side = robot::eye_on_approach_axis(io.cell().arms[effector::index(arm)]);
  for (const auto& [sideways, further] :
       {std::pair{1.0, 0.0}, {1.0, 0.05}, {0.5, 0.05}, {0.5, 0.10}, {0.0, 0.12}})
    offsets_.push_back(sideways * side + Eigen::Vector3d(0, 0, -back_m - further));
  const std::string prefix(effector::name(arm));
  auto& sp = *io.space();
  // Reach's internal variables, "arm1/reach/<name>".
  const auto internal = [&]<typename T>(T, const char* name, const char* unit, const char* what) {
    return sp.declare<T>(prefix + "/reach/" + name, unit, SignalOrigin::Internal, what);
  };
  const Eigen::Isometry3d pose{};
  expected_ = internal(pose, "cube_expected", "",
                       "where the cube is expected: the holder's measured pose and grip, or the "
                       "plan's");
  index_ = internal(0.0, "look_pose", "", "the look pose in use (-1: none reachable)");
  next_ =
      internal(0.0, "next_look_pose", "", "the next reachable look pose after a miss (-1: none)");
  sighted_ = internal(false, "sighted", "", "the eye camera found the cube near where expected");
  shift_m_ = internal(0.0, "goal_shift_m", "m", "how far the sighting moved the goal");
  tilt_rad_ =
      internal(0.0, "seen_tilt_rad", "rad", "the sighted cube's rotation from the expected one");
  if (!servo_.on) return;
  aimed_ = internal(pose, "aimed_goal", "", "the goal on the cube where expected");
  servo_error_m_ = internal(0.0, "servo_error_m", "m", "the visual servo's translation error");
  servo_error_rad_ =
      internal(0.0, "servo_error_rad", "rad", "the visual servo's rotation error (theta-u angle)");
  servo_speed_ = internal(0.0, "servo_speed_mps", "m/s", "the visual servo's tool speed");
  servo_change_m_ =
      internal(0.0, "servo_change_m", "m", "how far the last capture moved the servo's goal");
  servo_settled_ =
      internal(0.0, "servo_settled", "", "captures in a row within the servo's limits");
  servo_misses_ = internal(0.0, "servo_misses", "", "captures in a row that did not find the cube");
  servo_captures_ = internal(0.0, "servo_captures", "", "the servo's captures so far");
  servo_next_s_ = internal(0.0, "servo_next_capture_s", "s", "when the servo captures next");
}

std::vector<skill::SignalRef> ReachLook::start_writes() const {
  if (servo_.on) return {goal_, expected_, index_, aimed_};
  return {goal_, expected_, index_};
}

Eigen::Isometry3d ReachLook::start(skill::State& x, const Eigen::Isometry3d& planned_goal) const {
  const Eigen::Isometry3d expected =
      holder_ ? x.get(io_->signals(holder_->arm).tool_pose) * holder_->T_tool_cube : cube_planned_;
  x.set(expected_, expected);
  const Eigen::Isometry3d goal = expected * cube_planned_.inverse() * planned_goal;
  if (servo_.on) x.set(aimed_, goal);
  const int i = reachable_from(goal, 0);
  x.set(index_, static_cast<double>(i));
  x.set(goal_, i >= 0 ? goal : unsighted(goal));
  return i >= 0 ? pose(goal, i) : x.get(goal_) * Eigen::Translation3d(0, 0, -approach_m_);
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

void ReachLook::servo_capture(skill::State& x) const {
  CellIo& io = *io_;
  effector::CameraInfo info;
  const effector::Image img = io.capture(std::string(effector::name(arm_)) + "_eye", &info);
  const Eigen::Isometry3d expected = x.get(expected_);
  const auto seen = io.localizer()->locate(img, info, expected);
  x.set(servo_captures_, x.get(servo_captures_) + 1);
  control::ArmController& arm = io.controller(arm_);
  if (!seen) {
    x.set(servo_misses_, x.get(servo_misses_) + 1);
    x.set(servo_settled_, 0.0);
    return;
  }
  x.set(servo_misses_, 0.0);
  // The goal moves with the seen centre and turns with the seen rotation about the approach.
  const Eigen::Isometry3d aimed = x.get(aimed_);
  const Eigen::Vector3d axis = aimed.linear().col(2);
  const Eigen::AngleAxisd turn(seen->T_world_cube.linear() * expected.linear().transpose());
  const double about_axis = (turn.angle() * turn.axis()).dot(axis);
  const Eigen::Vector3d c0 = expected.translation(), c1 = seen->T_world_cube.translation();
  const Eigen::Isometry3d seen_goal = Eigen::Translation3d(c1) *
                                      Eigen::AngleAxisd(about_axis, axis) *
                                      Eigen::Translation3d(-c0) * aimed;
  // Each capture's centre is off by up to a millimetre along the view (one face face-on): the
  // goal takes `smoothing` of the way to the seen one.
  const Eigen::Isometry3d last = x.get(goal_);
  Eigen::Isometry3d goal = last;
  const double k = servo_.smoothing;
  goal.translation() += k * (seen_goal.translation() - last.translation());
  goal.linear() = Eigen::Quaterniond(last.linear())
                      .slerp(k, Eigen::Quaterniond(seen_goal.linear()))
                      .toRotationMatrix();
  const double change = (goal.translation() - last.translation()).norm();
  x.set(goal_, goal);
  const int i = std::max(0, static_cast<int>(x.get(index_)));
  arm.set_servo_goal(io.T_world_base(arm_).inverse() * pose(goal, i));
  const control::PoseServo& s = arm.servo();
  x.set(servo_error_m_, s.error_m());
  x.set(servo_error_rad_, s.error_rad());
  x.set(servo_speed_, s.speed_mps());
  x.set(servo_change_m_, change);
  const bool within = s.error_m() <= servo_.max_error_m && s.error_rad() <= servo_.max_error_rad &&
                      s.speed_mps() <= servo_.max_speed_mps && change <= servo_.max_error_m;
  x.set(servo_settled_, within ? x.get(servo_settled_) + 1 : 0.0);
  x.set(shift_m_, (c1 - c0).norm());
}

void ReachLook::add_servo(Automaton& a, const skill::Guard& contact,
                          const skill::Reset& stop) const {
  a.mode("servo", "position-based visual servo of the look pose on the cube as seen")
      .terminal("cube_lost", ModeKind::Failure, "the servo's captures no longer find the cube");
  const ReachLook self = *this;
  a.flow("servo",
         {fmt::format("on entry servo the tool to the look pose (gain {:g}/s); every {:g} s "
                      "capture '{}_eye' and move the goal with the seen centre and its rotation "
                      "about the approach axis",
                      servo_.gains.gain_per_s, servo_.period_s, effector::name(arm_)),
          {goal_, servo_error_m_, servo_error_rad_, servo_speed_, servo_change_m_, servo_settled_,
           servo_misses_, servo_captures_, servo_next_s_, shift_m_},
          [self](skill::FlowContext& c) {
            CellIo& io = *self.io_;
            if (c.entered) {
              const int i = std::max(0, static_cast<int>(c.x.get(self.index_)));
              io.controller(self.arm_).servo_tool(
                  io.T_world_base(self.arm_).inverse() * self.pose(c.x.get(self.goal_), i),
                  self.servo_.gains);
              c.x.set(self.servo_settled_, 0.0);
              c.x.set(self.servo_misses_, 0.0);
              c.x.set(self.servo_captures_, 0.0);
              c.x.set(self.servo_next_s_, c.time_in_mode + self.servo_.period_s);
              return;
            }
            if (c.time_in_mode < c.x.get(self.servo_next_s_)) return;
            c.x.set(self.servo_next_s_, c.time_in_mode + self.servo_.period_s);
            self.servo_capture(c.x);
          }});
  a.edge("servo", "align",
         Guard::above("servo_settled", servo_settled_, servo_.settled - 0.5).named("converged"));
  a.edge("servo", "cube_lost",
         Guard::above("servo_misses", servo_misses_, servo_.lost - 0.5).named("cube_lost"), stop);
  a.edge("servo", "unexpected_contact", contact.named("unexpected_contact"), stop);
  a.invariant("servo", within_time("servo_in_time", servo_.timeout_s));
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
  a.flow("align",
         {fmt::format("Cartesian trajectory to goal * Tz(-{:g} m), all axes position", approach_m_),
          {},
          [self](skill::FlowContext& c) {
            if (!c.entered) return;
            const Eigen::Isometry3d pre =
                c.x.get(self.goal_) * Eigen::Translation3d(0, 0, -self.approach_m_);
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
  if (servo_.on) add_servo(a, contact, stop);
  a.edge("look", servo_.on ? "servo" : "align", (captured && found).named("sighted"));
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
