#include "bimanip/skill/library/cell_io.hpp"

#include <cmath>

#include "bimanip/skill/library/signal_names.hpp"

namespace bimanip::skill::library {

using skill::SignalOrigin;
namespace names = signal_names;

namespace {

constexpr double kTareSettleS = 0.2;  // holding before the F/T bias is taken

// The sensor signal of `arm` that `n` names, in `n`'s unit.
template <class T>
skill::Signal<T> declare(skill::SignalSpace& space, Arm arm, const names::ArmSignalName& n,
                         const std::string& description = {}) {
  return space.declare<T>(names::full_name(arm, n), std::string(n.unit), SignalOrigin::Sensor,
                          description);
}

}  // namespace

CellIo::CellIo(effector::CellHardware& hardware, const robot::CellModel& cell, CellIoConfig config)
    : hw_(&hardware), cell_(cell), config_(config), space_(std::make_shared<skill::SignalSpace>()) {
  for (Arm arm : effector::kArms) {
    const int a = index(arm);
    kin_[a] = std::make_unique<robot::ArmKinematics>(cell_.arms[a]);
    // The payload's weight is compensated with the model's gripper, unless the config names one.
    control::ArmControllerConfig controller = config_.controller;
    const robot::GripperModel& g = cell_.arms[a].gripper;
    if (controller.payload.mass_kg <= 0) controller.payload = {g.mass_kg, g.com_sensor_m};
    controllers_[a] = std::make_unique<control::ArmController>(*kin_[a], controller);
    auto& s = signals_[a];
    auto& sp = *space_;
    s.tool_pose = declare<Eigen::Isometry3d>(sp, arm, names::kToolPose, "measured T_world_tool");
    s.force = declare<Eigen::Vector3d>(sp, arm, names::kWristForce, "contact force, tool frame");
    s.torque = declare<Eigen::Vector3d>(sp, arm, names::kWristTorque, "contact torque, tool frame");
    s.force_norm = declare<double>(sp, arm, names::kWristForceNorm);
    s.applied_tz = declare<double>(sp, arm, names::kWristAppliedTz,
                                   "torque the arm applies about its approach axis");
    s.roll = declare<double>(sp, arm, names::kJoint6Position);
    s.width = declare<double>(sp, arm, names::kGripperWidth);
    s.normal_force = declare<double>(sp, arm, names::kGripperNormalForce, "smaller pad force");
    s.slip_ratio = declare<double>(sp, arm, names::kGripperSlipRatio,
                                   "tangential load over estimated friction capacity");
    s.jaw0_contact = declare<bool>(sp, arm, names::kJaw0Contact);
    s.jaw1_contact = declare<bool>(sp, arm, names::kJaw1Contact);
    s.both_contacts = declare<bool>(sp, arm, names::kBothContacts);
    s.any_contact = declare<bool>(sp, arm, names::kAnyContact);
    s.motion_done = declare<bool>(sp, arm, names::kMotionDone);
  }
  cube_pose_ = space_->declare<Eigen::Isometry3d>(
      std::string(names::kCubePose), "", SignalOrigin::Internal, "T_world_cube, from Localize");
}

void CellIo::initialize() {
  for (Arm arm : effector::kArms) controllers_[index(arm)]->reset(hw_->read(arm));
  // The bias is taken at rest: the servos hold the arms first. (A simulated arm starts with no
  // servo torque, falling for its first step, and its sensor then reads no payload at all.)
  const int steps = static_cast<int>(std::ceil(kTareSettleS / hw_->servo_period_s()));
  for (int i = 0; i < steps; ++i) servo_step();
  for (Arm arm : effector::kArms) controllers_[index(arm)]->tare(hw_->read(arm));
}

void CellIo::sense(skill::State& x) {
  for (Arm arm : effector::kArms) {
    const int a = index(arm);
    const auto& s = signals_[a];
    const auto& ctl = *controllers_[a];
    const effector::ArmSensors& raw = hw_->read(arm);
    x.set(s.tool_pose, cell_.T_world_base[a] * ctl.T_base_tool_measured());
    const Eigen::Vector3d f = -ctl.applied_wrench_tool().force;
    x.set(s.force, f);
    x.set(s.torque, Eigen::Vector3d(-ctl.applied_wrench_tool().torque));
    x.set(s.force_norm, f.norm());
    x.set(s.applied_tz, ctl.applied_wrench_tool().torque.z());
    x.set(s.roll, raw.joints.position[5]);
    x.set(s.width, raw.gripper.width_m);
    const auto& pads = raw.gripper.jaw_normal_force_n;
    x.set(s.normal_force, std::min(pads[0], pads[1]));
    // Tangential: everything but the jaw-closing axis (tool y).
    const double capacity = config_.friction_estimate * (pads[0] + pads[1]);
    x.set(s.slip_ratio, capacity > 0.1 ? std::hypot(f.x(), f.z()) / capacity : 0.0);
    x.set(s.jaw0_contact, raw.gripper.jaw_contact[0]);
    x.set(s.jaw1_contact, raw.gripper.jaw_contact[1]);
    x.set(s.both_contacts, raw.gripper.jaw_contact[0] && raw.gripper.jaw_contact[1]);
    x.set(s.any_contact, raw.gripper.jaw_contact[0] || raw.gripper.jaw_contact[1]);
    x.set(s.motion_done, ctl.motion_done());
  }
}

effector::Image CellIo::capture(std::string_view camera, effector::CameraInfo* info) {
  effector::Image image = hw_->capture(camera, info);
  if (info == nullptr) return image;
  for (Arm arm : effector::kArms) {
    if (camera != std::string(effector::name(arm)) + "_eye") continue;
    const int a = index(arm);
    info->T_world_camera = cell_.T_world_base[a] *
                           kin_[a]->T_base_flange(hw_->read(arm).joints.position) *
                           cell_.arms[a].T_flange_camera;
  }
  return image;
}

void CellIo::servo_step() {
  const double dt = hw_->servo_period_s();
  for (Arm arm : effector::kArms)
    hw_->write(arm, controllers_[index(arm)]->update(hw_->read(arm), dt));
  hw_->step();
}

void CellIo::move_tool_world(Arm arm, const Eigen::Isometry3d& T_world_tool,
                             const control::CartesianLimits& limits,
                             const control::AxisSettings& axes) {
  controller(arm).move_tool(T_world_base(arm).inverse() * T_world_tool, limits, axes);
}

skill::Guard motion_finished(const CellIo& io, Arm arm, const std::string& name) {
  return (skill::Guard::is_true(name, io.signals(arm).motion_done) &&
          skill::Guard::after("started", 1e-6))
      .named(name);
}

skill::Guard within_time(const std::string& name, double seconds) {
  return (!skill::Guard::after(name, seconds)).named(name);
}

skill::Flow hold_flow(CellIo& io, Arm arm) {
  CellIo* iop = &io;
  return {"hold", {}, [iop, arm](skill::FlowContext& c) {
            if (c.entered) iop->controller(arm).hold();
          }};
}

skill::Reset hold_reset(CellIo& io, Arm arm, std::string name) {
  CellIo* iop = &io;
  return {std::move(name), {}, [iop, arm](skill::State&) { iop->controller(arm).hold(); }};
}

}  // namespace bimanip::skill::library
