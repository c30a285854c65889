#pragma once
// Position-force control per Cartesian axis of a task frame (the tool frame at the reference):
// each of the six axes (x, y, z, rot x, rot y, rot z) either follows the reference pose or
// regulates the wrench the robot applies along it to a set-point, through an admittance
//   M e'' + D e' + K e = f_set - f_applied
// whose offset e displaces the reference. MRROC++ turned a face compliant in Fx, Fy, Fz and Tz
// with a torque set-point: compliant_turn() gives that selection. The commanded pose is turned
// into joint commands by damped-least-squares differential kinematics on the commanded joints.

#include <array>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::control {

using effector::JointVector;
using effector::Wrench;
using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class AxisMode : std::uint8_t { Position, Force };

struct AxisSetting {
  AxisMode mode = AxisMode::Position;
  double setpoint = 0.0;   // N or N m the robot applies along the axis (force mode)
  double stiffness = 0.0;  // K: N/m or N m/rad (0: pure force regulation)
  double damping = 400.0;  // D: N s/m or N m s/rad
  double inertia = 2.0;    // M: kg or kg m^2
};
using AxisSettings = std::array<AxisSetting, 6>;

AxisSettings all_position();
// Compliant in Fx, Fy, Fz (zero force) and Tz (torque set-point), position in Tx, Ty.
AxisSettings compliant_turn(double torque_setpoint_nm);
// Compliant in Fx, Fy, Fz (zero force), position in all rotations: a hand that must not fight
// another one holding the same object.
AxisSettings compliant_translation();

struct PositionForceConfig {
  double ik_gain = 0.5;        // fraction of the pose error corrected per servo step
  double ik_damping = 0.02;    // damped least squares lambda
  double max_offset_m = 0.05;  // admittance offsets are bounded (a runaway is a fault)
  double max_offset_rad = 2.0;
  double position_return_time_s = 0.2;  // an axis switched back to position fades its offset
};

class PositionForceController {
 public:
  PositionForceController(const robot::ArmKinematics& kinematics, PositionForceConfig config = {});

  void reset(const JointVector& q);         // command := q, reference := FK(q), offsets := 0
  void set_axes(const AxisSettings& axes);  // throws naming the axis with a bad setting
  void set_reference(const Eigen::Isometry3d& T_base_ref,
                     const Eigen::Vector3d& v_ref = Eigen::Vector3d::Zero(),
                     const Eigen::Vector3d& w_ref = Eigen::Vector3d::Zero());
  // One servo period: `applied_tool` is the wrench the robot applies, in the tool frame.
  void update(const Wrench& applied_tool, double dt);

  [[nodiscard]] const JointVector& q_command() const { return q_cmd_; }
  [[nodiscard]] const JointVector& qd_command() const { return qd_cmd_; }
  [[nodiscard]] Eigen::Isometry3d T_base_target() const;  // reference displaced by the offset
  [[nodiscard]] const Eigen::Isometry3d& T_base_reference() const { return T_ref_; }
  [[nodiscard]] const Vector6d& offset() const { return e_; }
  [[nodiscard]] const AxisSettings& axes() const { return axes_; }

 private:
  [[nodiscard]] Eigen::Matrix3d R_reference_tool() const;  // the offset's rotation

  const robot::ArmKinematics* kin_;
  PositionForceConfig config_;
  AxisSettings axes_ = all_position();
  Eigen::Isometry3d T_ref_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_ref_ = Eigen::Vector3d::Zero();
  Vector6d e_ = Vector6d::Zero();
  Vector6d e_dot_ = Vector6d::Zero();
  JointVector q_cmd_ = JointVector::Zero();
  JointVector qd_cmd_ = JointVector::Zero();
};

}  // namespace bimanip::control
