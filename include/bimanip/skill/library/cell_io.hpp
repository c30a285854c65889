#pragma once
// The skills' view of a two-arm cell: an Environment for the engine that owns one ArmController
// per arm over any CellHardware (the MuJoCo cell, the test plant, a real driver). sense() writes
// the named signals the skills' guards read; servo_step() runs the control programs and one
// hardware step. Poses in signals are world-frame; the controllers work in each arm's base.

#include <array>
#include <memory>
#include <optional>

#include "bimanip/control/arm_controller.hpp"
#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/library/cube_localizer.hpp"

namespace bimanip::skill::library {

using effector::Arm;
using skill::Signal;

// Per arm (names "arm1/...", listed in signal_names.hpp, described in docs/interfaces.md): what
// guards read.
struct ArmSignals {
  Signal<Eigen::Isometry3d> tool_pose;  // measured T_world_tool
  Signal<Eigen::Vector3d> force;   // contact force on the tool, tool frame (bias, gravity removed)
  Signal<Eigen::Vector3d> torque;  // contact torque about the tool point, tool frame
  Signal<double> force_norm;       // |force|
  Signal<double> applied_tz;       // torque the robot applies about its approach axis
  Signal<double> roll;             // joint6 position: the face-turning joint
  Signal<double> width;            // gripper width
  Signal<double> normal_force;     // smaller of the two pads' normal forces
  Signal<double> slip_ratio;       // tangential load / (mu_est * total normal force)
  Signal<bool> jaw0_contact, jaw1_contact, both_contacts, any_contact;
  Signal<bool> motion_done;  // the arm's trajectory has finished
};

struct CellIoConfig {
  // Admittance bounds, speeds; a payload of 0 kg (the default) means the cell model's gripper.
  control::ArmControllerConfig controller;
  double friction_estimate = 0.8;  // mu assumed by the slip ratio
};

class CellIo final : public skill::Environment {
 public:
  CellIo(effector::CellHardware& hardware, const robot::CellModel& cell, CellIoConfig config = {});

  // Environment.
  void sense(skill::State& x) override;
  void servo_step() override;
  [[nodiscard]] double servo_period_s() const override { return hw_->servo_period_s(); }

  // Hold every arm where it is for 0.2 s (servo steps of the hardware), then take the F/T bias
  // at rest (no contact assumed). Call before a run.
  void initialize();

  [[nodiscard]] const std::shared_ptr<skill::SignalSpace>& space() const { return space_; }
  [[nodiscard]] const ArmSignals& signals(Arm arm) const { return signals_[index(arm)]; }
  [[nodiscard]] Signal<Eigen::Isometry3d> cube_pose() const { return cube_pose_; }
  control::ArmController& controller(Arm arm) { return *controllers_[index(arm)]; }
  [[nodiscard]] const Eigen::Isometry3d& T_world_base(Arm arm) const {
    return cell_.T_world_base[index(arm)];
  }
  effector::CellHardware& hardware() { return *hw_; }
  // An image as the controller knows it: an eye-in-hand camera's pose ("arm1_eye", "arm2_eye")
  // comes from the measured joints and the model's base and flange-to-camera transforms, not
  // from the hardware; other cameras keep the extrinsics the hardware reports (calibrated).
  effector::Image capture(std::string_view camera, effector::CameraInfo* info);
  [[nodiscard]] const robot::CellModel& cell() const { return cell_; }

  void set_localizer(CubeLocalizer* localizer) { localizer_ = localizer; }
  [[nodiscard]] CubeLocalizer* localizer() const { return localizer_; }

  // Kept from one skill to the next, as the hands' eye cameras measure them (world; a base error
  // moves a hand about alike wherever the cube is handled):
  // - frame_offset: where this hand's kinematics see the cube against where the localize camera
  //   has it: sighted at the cube as localized, or once, at its first sighting of a cube the
  //   other hand put, from that hand's (none before). A carry moves its via-points by it, so
  //   that a put-down lands where the camera saw the post.
  // - relative_offset: how far this hand last sighted the cube from where the other hand's
  //   kinematics put it (none before). A Reach that cannot sight the cube moves its goal by it,
  //   or by the two frame offsets' difference before the first. Kept apart: chaining the two
  //   hands' sightings at every hand-over would add up their errors (2 mm per hand-over on
  //   seed 38's arm2 base error).
  [[nodiscard]] const std::optional<Eigen::Vector3d>& frame_offset(Arm arm) const {
    return frame_offset_[index(arm)];
  }
  void set_frame_offset(Arm arm, const Eigen::Vector3d& offset) {
    frame_offset_[index(arm)] = offset;
  }
  [[nodiscard]] const std::optional<Eigen::Vector3d>& relative_offset(Arm arm) const {
    return relative_offset_[index(arm)];
  }
  void set_relative_offset(Arm arm, const Eigen::Vector3d& offset) {
    relative_offset_[index(arm)] = offset;
  }
  // Whose kinematics put the cube where it stands: the hand whose carry placed it without a frame
  // correction; none: where the localize camera's frame has it (as localized, or placed by a
  // frame-corrected carry). Move sets it; a Reach for a cube no hand holds expects it there.
  [[nodiscard]] const std::optional<Arm>& placed_in_frame_of() const { return placed_in_frame_of_; }
  void set_placed_in_frame_of(std::optional<Arm> arm) { placed_in_frame_of_ = arm; }
  // Back to none measured (a new localize camera's frame starts them again).
  void forget_frame_offsets() {
    frame_offset_ = {};
    relative_offset_ = {};
    placed_in_frame_of_.reset();
  }

  // Convenience for flows: Cartesian goals in the world frame.
  void move_tool_world(Arm arm, const Eigen::Isometry3d& T_world_tool,
                       const control::CartesianLimits& limits,
                       const control::AxisSettings& axes = control::all_position());

 private:
  effector::CellHardware* hw_;
  robot::CellModel cell_;
  CellIoConfig config_;
  std::array<std::unique_ptr<robot::ArmKinematics>, 2> kin_;
  std::array<std::unique_ptr<control::ArmController>, 2> controllers_;
  std::shared_ptr<skill::SignalSpace> space_;
  std::array<ArmSignals, 2> signals_;
  Signal<Eigen::Isometry3d> cube_pose_;
  CubeLocalizer* localizer_ = nullptr;
  std::array<std::optional<Eigen::Vector3d>, 2> frame_offset_, relative_offset_;
  std::optional<Arm> placed_in_frame_of_;
};

// Guard: the arm's motion has finished and the mode has run at least one macro-step (so a
// "done" left over from the previous motion does not fire at once).
skill::Guard motion_finished(const CellIo& io, Arm arm, const std::string& name);
// Invariant: the mode has not run longer than `seconds`.
skill::Guard within_time(const std::string& name, double seconds);
// The arm stiffens where its command is (every axis position-controlled, admittance offsets
// folded in): a halting path's flow, and a reset ending a motion a compliant hand made.
skill::Flow hold_flow(CellIo& io, Arm arm);
skill::Reset hold_reset(CellIo& io, Arm arm, std::string name = "hold: all axes position");

}  // namespace bimanip::skill::library
