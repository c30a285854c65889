#pragma once
// The control programs of one arm, run at the servo rate: joint-space or Cartesian motions
// (trajectory generators feeding the position-force controller), gripper control and F/T
// compensation. Skills set goals on it; update() turns one sensor reading into one ArmCommand.

#include <optional>

#include "bimanip/control/cartesian_trajectory.hpp"
#include "bimanip/control/gripper_controller.hpp"
#include "bimanip/control/joint_path_trajectory.hpp"
#include "bimanip/control/joint_trajectory.hpp"
#include "bimanip/control/pose_servo.hpp"
#include "bimanip/control/position_force_controller.hpp"
#include "bimanip/control/wrench_compensation.hpp"

namespace bimanip::control {

struct ArmControllerConfig {
  Payload payload;  // what hangs below the F/T sensor (the gripper)
  PositionForceConfig position_force;
  double gripper_speed_mps = 0.05;       // the jaws' reference speed where they may meet an object
  double gripper_fast_speed_mps = 0.15;  // closing above the object's width plus a margin
  double joint_speed_scale = 1.0;        // fraction of the model's joint limits used by joint moves
};

class ArmController {
 public:
  ArmController(const robot::ArmKinematics& kinematics, ArmControllerConfig config = {});

  // Hold where the arm is (command := measured joints, gripper at its width).
  void reset(const effector::ArmSensors& sensors);
  void tare(const effector::ArmSensors& sensors);  // F/T bias at the present pose, no contact

  // Goals. Cartesian goals are tool poses in the arm's base frame.
  void hold();  // stop the motion where the command is, all axes position-controlled
  void move_joints(const JointVector& goal);
  // Through every via-point without stopping (JointPathTrajectory), from where the command is.
  void move_joint_path(const std::vector<JointVector>& via, JointPathOptions options = {});
  // Of the last move_joint_path: the via-point (index into `via`) the arm is heading for.
  [[nodiscard]] int path_heading_for() const;
  void move_tool(const Eigen::Isometry3d& T_base_goal, const CartesianLimits& limits,
                 const AxisSettings& axes = all_position());
  void set_axes(const AxisSettings& axes);
  // A visual servo's motion (PoseServo) from where the command is, all axes position-controlled;
  // set_servo_goal moves its goal (base frame) as the camera sees the target. Done once its error
  // and speed have vanished (under 0.1 mm, 0.01 degree, 0.1 mm/s); the skill decides sooner.
  void servo_tool(const Eigen::Isometry3d& T_base_goal, const PoseServoGains& gains);
  void set_servo_goal(const Eigen::Isometry3d& T_base_goal) { servo_.set_goal(T_base_goal); }
  [[nodiscard]] const PoseServo& servo() const { return servo_; }
  GripperController& gripper() { return gripper_; }

  // One servo period.
  effector::ArmCommand update(const effector::ArmSensors& sensors, double dt);

  [[nodiscard]] bool motion_done() const;
  [[nodiscard]] double motion_time_left() const;
  // What the robot applies on its environment, tool frame, after bias, gravity and the payload's
  // inertia are removed.
  [[nodiscard]] const Wrench& applied_wrench_tool() const { return applied_tool_; }
  [[nodiscard]] const Eigen::Isometry3d& T_base_tool_measured() const { return T_tool_measured_; }
  [[nodiscard]] Eigen::Isometry3d T_base_tool_commanded() const { return pf_.T_base_target(); }
  [[nodiscard]] const PositionForceController& position_force() const { return pf_; }
  [[nodiscard]] const robot::ArmKinematics& kinematics() const { return *kin_; }

 private:
  void measure(const effector::ArmSensors& sensors);
  [[nodiscard]] Eigen::Vector3d payload_acceleration(const effector::JointState& joints) const;

  enum class Motion { Hold, Joint, JointPath, Cartesian, Servo };
  const robot::ArmKinematics* kin_;
  ArmControllerConfig config_;
  PositionForceController pf_;
  GripperController gripper_;
  WrenchCompensator compensator_;
  Motion motion_ = Motion::Hold;
  JointTrajectory joint_traj_;
  JointPathTrajectory path_traj_;
  CartesianTrajectory cart_traj_;
  PoseServo servo_;
  double t_motion_ = 0.0;
  JointVector qdd_command_ = JointVector::Zero();  // the last servo step's joint acceleration
  Wrench applied_tool_;
  Eigen::Isometry3d T_tool_measured_ = Eigen::Isometry3d::Identity();
};

}  // namespace bimanip::control
