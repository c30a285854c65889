#include "bimanip/control/position_force_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bimanip::control {

namespace {
constexpr const char* kAxisNames[6] = {"x", "y", "z", "rot_x", "rot_y", "rot_z"};
}

AxisSettings all_position() { return AxisSettings{}; }

AxisSettings compliant_turn(double torque_setpoint_nm) {
  AxisSettings axes = all_position();
  for (int i : {0, 1, 2}) axes[i] = {AxisMode::Force, 0.0, 0.0, 400.0, 2.0};
  axes[5] = {AxisMode::Force, torque_setpoint_nm, 0.0, 4.0, 0.02};
  return axes;
}

AxisSettings compliant_translation() {
  AxisSettings axes = compliant_turn(0.0);
  axes[5] = AxisSetting{};
  return axes;
}

PositionForceController::PositionForceController(const robot::ArmKinematics& kinematics,
                                                 PositionForceConfig config)
    : kin_(&kinematics), config_(config) {}

void PositionForceController::reset(const JointVector& q) {
  q_cmd_ = q;
  qd_cmd_.setZero();
  T_ref_ = kin_->T_base_tool(q);
  v_ref_.setZero();
  w_ref_.setZero();
  e_.setZero();
  e_dot_.setZero();
}

void PositionForceController::set_axes(const AxisSettings& axes) {
  for (int i = 0; i < 6; ++i) {
    const AxisSetting& a = axes[i];
    if (a.mode == AxisMode::Force &&
        (!(a.inertia > 0) || !(a.damping > 0) || a.stiffness < 0 || !std::isfinite(a.setpoint))) {
      throw std::invalid_argument(
          std::string("position-force axis ") + kAxisNames[i] +
          ": force mode needs inertia > 0, damping > 0, stiffness >= 0 and a finite set-point");
    }
  }
  axes_ = axes;
}

void PositionForceController::set_reference(const Eigen::Isometry3d& T_base_ref,
                                            const Eigen::Vector3d& v_ref,
                                            const Eigen::Vector3d& w_ref) {
  T_ref_ = T_base_ref;
  v_ref_ = v_ref;
  w_ref_ = w_ref;
}

Eigen::Isometry3d PositionForceController::T_base_target() const {
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = e_.head<3>();
  offset.linear() = R_reference_tool();
  return T_ref_ * offset;  // the offset is expressed in the reference (task) frame
}

Eigen::Matrix3d PositionForceController::R_reference_tool() const {
  const double angle = e_.tail<3>().norm();
  if (!(angle > 1e-12)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, e_.tail<3>() / angle).toRotationMatrix();
}

void PositionForceController::update(const Wrench& applied_tool, double dt) {
  // The offsets live in the reference (task) frame, the reading in the tool frame, which the
  // rotational offset turns away from it (a quarter turn about z under a torque set-point):
  // regulate the wrench along the task axes, or the x/y admittance is fed the other axis' force.
  const Eigen::Matrix3d R = R_reference_tool();
  Vector6d f;
  f << R * applied_tool.force, R * applied_tool.torque;
  for (int i = 0; i < 6; ++i) {
    const AxisSetting& a = axes_[i];
    if (a.mode == AxisMode::Force) {
      const double acc =
          (a.setpoint - f[i] - a.damping * e_dot_[i] - a.stiffness * e_[i]) / a.inertia;
      e_dot_[i] += acc * dt;  // semi-implicit Euler
      e_[i] += e_dot_[i] * dt;
    } else {
      const double fade = std::min(1.0, dt / config_.position_return_time_s);
      e_[i] -= fade * e_[i];
      e_dot_[i] = 0.0;
    }
    const double bound = i < 3 ? config_.max_offset_m : config_.max_offset_rad;
    if (std::abs(e_[i]) > bound) {
      e_[i] = std::copysign(bound, e_[i]);
      e_dot_[i] = 0.0;
    }
  }
  // Differential kinematics from the commanded joints toward the target pose.
  const Eigen::Isometry3d T_target = T_base_target();
  const Eigen::Isometry3d T_cmd = kin_->T_base_tool(q_cmd_);
  Vector6d twist;
  twist.head<3>() = v_ref_ + config_.ik_gain / dt * (T_target.translation() - T_cmd.translation());
  const Eigen::AngleAxisd rot(T_target.rotation() * T_cmd.rotation().transpose());
  twist.tail<3>() = w_ref_ + config_.ik_gain / dt * rot.angle() * rot.axis();
  const robot::Jacobian J = kin_->jacobian(q_cmd_);
  const Eigen::Matrix<double, 6, 6> JJ_T =
      J * J.transpose() +
      config_.ik_damping * config_.ik_damping * Eigen::Matrix<double, 6, 6>::Identity();
  JointVector qd = J.transpose() * JJ_T.ldlt().solve(twist);
  // Scale down uniformly if a joint would exceed its velocity limit (keeps the direction).
  double scale = 1.0;
  const auto& joints = kin_->model().joints;
  for (int j = 0; j < effector::kArmDof; ++j) {
    const double vmax = joints[j].max_velocity_radps;
    if (std::abs(qd[j]) > vmax) scale = std::min(scale, vmax / std::abs(qd[j]));
  }
  qd_cmd_ = scale * qd;
  q_cmd_ += qd_cmd_ * dt;
}

}  // namespace bimanip::control
