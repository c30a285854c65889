#pragma once
// Reach's look before the approach: the hand's eye camera sights the cube and the goal moves as
// far as the cube's centre is from where it was expected. The sighting and the goal are both in
// this arm's frame, so its own base error cancels.
//
// Where the cube is expected: held by the other hand, where that hand's measured pose and its
// grip (the plan's hand-to-cube transform) put it, so the hand-overs' errors do not add up;
// otherwise where the plan has it (where the localize camera saw it, or where a hand's
// uncorrected carry put it down, in that hand's frame). The goal keeps its place on the
// expected cube.
//
// The camera sits beside the jaws (7 cm off the approach axis): from the jaws' pre-approach pose
// the cube is at the image's edge behind a finger. The look poses put the camera on the approach
// axis, from nearer to further back and less to the side; the hand takes the first it can reach
// in a straight line within its joint limits (they are not planned), and the next when a capture
// does not find the cube. None in reach or none finding it, the goal moves by this hand's last
// sighted offset from the other hand's kinematics (CellIo::relative_offset), or before the first
// by the two hands' frame offsets (each sighted at the cube as localized), and the edge says so.

#include <optional>
#include <vector>

#include "bimanip/control/cartesian_trajectory.hpp"
#include "bimanip/control/pose_servo.hpp"
#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::skill::library {

// The look as a position-based visual servo (Reach's `servo`): once sighted, the hand servoes
// its look pose on the cube as the camera sees it, a capture every period_s: the goal follows
// the seen centre and the seen rotation about the approach axis (one face seen face-on fixes
// its tilt only to about two degrees, no better than the plan's), the error decreasing
// exponentially (control::PoseServo). It ends when the error, the hand's speed and the last
// capture's change of the goal (max_error_m) stay under their limits for `settled` captures in a
// row, and
// fails when `lost` captures in a row do not find the cube, or after timeout_s.
struct ServoSettings {
  bool on = false;
  double period_s = 0.1;  // between captures (10 Hz)
  control::PoseServoGains gains;
  // The goal moves this fraction of the way to each capture's (a first-order filter of the
  // sightings, whose centres scatter by about a millimetre along the view).
  double smoothing = 0.5;
  // Settled: the error, the speed and the last capture's change of the goal within these (the
  // sightings' scatter, halved by the filter, is about 0.5 mm).
  double max_error_m = 0.0015, max_error_rad = 0.5 * M_PI / 180;
  double max_speed_mps = 0.005;
  int settled = 3;
  int lost = 3;
  double timeout_s = 4.0;
};

// Who holds the cube while a hand reaches for it, and how (the plan's hand-to-cube transform).
struct CubeHolder {
  Arm arm = Arm::A1;
  Eigen::Isometry3d T_tool_cube = Eigen::Isometry3d::Identity();
};

class ReachLook {
 public:
  // `goal`: Reach's world tool goal (the look moves it); `cube_planned`: where the plan put the
  // cube for that goal; `back_m`: the pre-approach distance, which places the look poses;
  // `approach_m`: how far back from the goal the approach starts (the align goes there);
  // `limits`: Reach's transit limits.
  ReachLook(CellIo& io, Arm arm, skill::Signal<Eigen::Isometry3d> goal,
            const Eigen::Isometry3d& cube_planned, std::optional<CubeHolder> holder, double back_m,
            double approach_m, const control::CartesianLimits& limits, ServoSettings servo = {});

  // On the transit's entry: sets the expected cube and the goal on it, and the look pose in use;
  // returns where the transit goes (that look pose, or the pre-approach pose of the goal moved by
  // the last sighted correction when no look pose is in reach).
  [[nodiscard]] Eigen::Isometry3d start(skill::State& x,
                                        const Eigen::Isometry3d& planned_goal) const;
  // What start() writes.
  [[nodiscard]] std::vector<skill::SignalRef> start_writes() const;
  // The look pose being used (-1: none reachable).
  [[nodiscard]] skill::Signal<double> index() const { return index_; }

  // Adds "look" (capture), "next_look" (move to the next look pose), with the servo on "servo"
  // (the visual servo of the look pose; its failures end in "cube_lost"), and "align" (to the
  // goal's pre-approach pose), which ends at `after` (Reach's approach); `contact` is Reach's
  // unexpected-contact guard, `stop` its stop reset.
  void add_modes(Automaton& a, const std::string& after, const skill::Guard& contact,
                 const skill::Reset& stop) const;

 private:
  [[nodiscard]] int reachable_from(const Eigen::Isometry3d& T_world_goal, int from) const;
  [[nodiscard]] Eigen::Isometry3d pose(const Eigen::Isometry3d& T_world_goal, int i) const;
  // The hand whose kinematics put the cube where it is expected: the holder, or for a cube no
  // hand holds CellIo::placed_in_frame_of (none: the localize camera's frame).
  [[nodiscard]] std::optional<Arm> expected_by() const;
  // The goal moved by the hands' sighted offsets (unchanged for a cube as localized).
  [[nodiscard]] Eigen::Isometry3d unsighted(const Eigen::Isometry3d& T_world_goal) const;
  void capture(skill::State& x) const;
  void servo_capture(skill::State& x) const;  // one servo cycle's image
  void add_servo(Automaton& a, const skill::Guard& contact, const skill::Reset& stop) const;

  CellIo* io_;
  Arm arm_;
  skill::Signal<Eigen::Isometry3d> goal_, expected_;
  Eigen::Isometry3d cube_planned_;
  std::optional<CubeHolder> holder_;
  double back_m_;
  double approach_m_;
  control::CartesianLimits limits_;
  std::vector<Eigen::Vector3d> offsets_;  // look poses: tool-frame offsets from the goal
  skill::Signal<double> index_, next_;
  skill::Signal<bool> sighted_;
  skill::Signal<double> shift_m_, tilt_rad_;
  ServoSettings servo_;
  // The goal on the expected cube (start()), from which each servo capture moves it.
  skill::Signal<Eigen::Isometry3d> aimed_;
  skill::Signal<double> servo_error_m_, servo_error_rad_, servo_speed_, servo_change_m_;
  skill::Signal<double> servo_settled_, servo_misses_, servo_captures_, servo_next_s_;
};

}  // namespace bimanip::skill::library
