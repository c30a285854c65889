#include "bimanip/control/arm_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace bimanip::control {

ArmController::ArmController(const robot::ArmKinematics& kinematics, ArmControllerConfig config)
    : kin_(&kinematics),
      config_(config),
      pf_(kinematics, config.position_force),
      gripper_(kinematics.model().gripper, config.gripper_speed_mps, config.gripper_fast_speed_mps),
      compensator_(config.payload) {}

void ArmController::measure(const effector::ArmSensors& s) {
  const Eigen::Isometry3d T_base_flange = kin_->T_base_flange(s.joints.position);
  const Eigen::Isometry3d T_base_sensor = T_base_flange * kin_->model().T_flange_sensor;
  T_tool_measured_ = T_base_flange * kin_->model().T_flange_tool;
  gripper_.measure(s.gripper.width_m);
  const Wrench contact_sensor =
      compensator_.compensate(s.wrist, T_base_sensor.rotation(), payload_acceleration(s.joints));
  const Wrench contact_tool =
      transform_wrench(contact_sensor, T_base_sensor.inverse() * T_tool_measured_);
  applied_tool_.force = -contact_tool.force;
  applied_tool_.torque = -contact_tool.torque;
}

// The payload's centre of mass, its acceleration in the base frame: along the joints' measured
// motion with the commanded acceleration.
Eigen::Vector3d ArmController::payload_acceleration(const effector::JointState& j) const {
  return kin_->flange_point_acceleration(
      j.position, j.velocity, qdd_command_,
      kin_->model().T_flange_sensor * compensator_.payload().com_sensor);
}

void ArmController::reset(const effector::ArmSensors& s) {
  pf_.reset(s.joints.position);
  pf_.set_axes(all_position());
  gripper_.reset(s.gripper.width_m);
  motion_ = Motion::Hold;
  measure(s);
}

void ArmController::tare(const effector::ArmSensors& s) {
  const Eigen::Isometry3d T_base_sensor =
      kin_->T_base_flange(s.joints.position) * kin_->model().T_flange_sensor;
  compensator_.tare(s.wrist, T_base_sensor.rotation(), payload_acceleration(s.joints));
  measure(s);
}

void ArmController::hold() {
  // Fold any admittance offset into the reference: hold where the command is now.
  pf_.reset(pf_.q_command());
  pf_.set_axes(all_position());
  motion_ = Motion::Hold;
}

void ArmController::move_joints(const JointVector& goal) {
  const JointLimits l = scaled_joint_limits(kin_->model(), config_.joint_speed_scale);
  joint_traj_ = JointTrajectory(pf_.q_command(), goal, l.velocity, l.acceleration);
  t_motion_ = 0.0;
  motion_ = Motion::Joint;
}

void ArmController::move_joint_path(const std::vector<JointVector>& via, JointPathOptions options) {
  if (via.empty()) throw std::invalid_argument("move_joint_path: no via-points");
  path_traj_ = joint_path_from(
      pf_.q_command(), via, scaled_joint_limits(kin_->model(), config_.joint_speed_scale), options);
  t_motion_ = 0.0;
  motion_ = Motion::JointPath;
}

int ArmController::path_heading_for() const {
  return motion_ == Motion::JointPath ? std::max(0, path_traj_.heading_for(t_motion_) - 1) : 0;
}

void ArmController::move_tool(const Eigen::Isometry3d& T_base_goal, const CartesianLimits& limits,
                              const AxisSettings& axes) {
  pf_.reset(pf_.q_command());  // start from where the command is, offsets folded in
  pf_.set_axes(axes);
  cart_traj_ = CartesianTrajectory(pf_.T_base_reference(), T_base_goal, limits);
  t_motion_ = 0.0;
  motion_ = Motion::Cartesian;
}

void ArmController::servo_tool(const Eigen::Isometry3d& T_base_goal, const PoseServoGains& gains) {
  pf_.reset(pf_.q_command());
  pf_.set_axes(all_position());
  servo_ = PoseServo(pf_.T_base_reference(), gains);
  servo_.set_goal(T_base_goal);
  t_motion_ = 0.0;
  motion_ = Motion::Servo;
}

void ArmController::set_axes(const AxisSettings& axes) { pf_.set_axes(axes); }

bool ArmController::motion_done() const { return motion_time_left() <= 0.0; }

double ArmController::motion_time_left() const {
  switch (motion_) {
    case Motion::Hold:
      return 0.0;
    case Motion::Joint:
      return std::max(0.0, joint_traj_.duration() - t_motion_);
    case Motion::JointPath:
      return std::max(0.0, path_traj_.duration() - t_motion_);
    case Motion::Cartesian:
      return std::max(0.0, cart_traj_.duration() - t_motion_);
    case Motion::Servo: {
      const bool still = servo_.error_m() < 1e-4 && servo_.error_rad() < 1.7e-4 &&
                         servo_.speed_mps() < 1e-4 && servo_.angular_speed_rps() < 1.7e-4;
      return still ? 0.0 : servo_.error_m() / std::max(servo_.speed_mps(), 1e-3);
    }
  }
  return 0.0;
}

effector::ArmCommand ArmController::update(const effector::ArmSensors& s, double dt) {
  measure(s);
  t_motion_ += dt;
  effector::ArmCommand cmd;
  if (motion_ == Motion::Joint || motion_ == Motion::JointPath) {
    const JointSample js =
        motion_ == Motion::Joint ? joint_traj_.sample(t_motion_) : path_traj_.sample(t_motion_);
    pf_.reset(js.position);
    cmd.position = js.position;
    cmd.velocity = js.velocity;
    qdd_command_ = js.acceleration;
  } else {
    qdd_command_.setZero();
    if (motion_ == Motion::Cartesian || motion_ == Motion::Servo) {
      const CartesianSample cs =
          motion_ == Motion::Cartesian ? cart_traj_.sample(t_motion_) : servo_.step(dt);
      pf_.set_reference(cs.pose, cs.linear_velocity, cs.angular_velocity);
    }
    pf_.update(applied_tool_, dt);
    cmd.position = pf_.q_command();
    cmd.velocity = pf_.qd_command();
  }
  gripper_.update(dt);
  cmd.gripper_width_m = gripper_.width_command();
  cmd.gripper_max_force_n = gripper_.force_limit();
  return cmd;
}

}  // namespace bimanip::control
