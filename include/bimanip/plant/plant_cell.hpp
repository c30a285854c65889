#pragma once
// A small two-arm cell with real dynamics, implementing CellHardware, for testing skills and
// control programs without MuJoCo (and as a fixture users can test their own skills on):
//   - each joint: inertia, viscous friction, a PD servo on the commanded position and velocity
//     with the model's torque limit, and the contact wrench fed back through J^T;
//   - each gripper: a jaw servo whose force saturates at the commanded force limit, tactile
//     pads reporting contact and normal force;
//   - a cube: a rigid body (position dynamics, fixed orientation) resting in a compliant holder
//     (the operator's hand of the paper) or on a table, held by the jaws through spring-damper
//     contacts with Coulomb friction (it slips when the load exceeds mu N), hit by jaw tips;
//   - one face layer of the cube, turning about a cube axis with break-away and kinetic friction,
//     a detent at the quarter positions and an injectable jam that a reverse wiggle clears;
//   - the wrist F/T: the contact wrench plus the gripper's weight, bias and seeded noise, in F_s;
//   - a global camera rendering the cube as a red square (pinhole projection).
// Simplifications, on purpose: no arm gravity (a gravity-compensated servo), no arm-arm or
// arm-cube collision other than the jaw tips, the cube body does not rotate.

#include <random>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::plant {

using effector::Arm;
using effector::JointVector;

struct PlantConfig {
  double servo_period_s = 0.002;
  int substeps = 4;
  JointVector joint_inertia =
      (JointVector() << 2.0, 3.0, 1.5, 0.2, 0.2, 0.03).finished();  // kg m^2
  double servo_bandwidth_radps = 150.0;  // PD gains from inertia: Kp = I w^2, Kd = 2 zeta I w
  double servo_damping_ratio = 0.9;
  double joint_viscous_friction = 0.5;  // N m s/rad
  // Gripper: jaw servo and pads.
  double gripper_mass_kg = 1.2;  // below the F/T sensor (its weight shows in the reading)
  Eigen::Vector3d gripper_com_sensor = Eigen::Vector3d(0, 0, 0.12);
  double jaw_servo_stiffness = 2e5;  // N/m on the width error, saturated at the force limit
  double jaw_servo_damping = 200.0;
  double jaw_moving_mass = 0.1;
  double pad_stiffness = 2e4;  // N/m per pad
  double pad_damping = 30.0;
  double jaw_friction = 0.8;  // Coulomb coefficient pad/cube
  double tip_half_thickness_m = 0.005;
  // Grip: spring-damper between the tool point and its anchor on the cube.
  double grip_stiffness = 2e4, grip_damping = 60.0;            // N/m, N s/m
  double grip_rot_stiffness = 100.0, grip_rot_damping = 0.05;  // N m/rad, N m s/rad
  double grip_torque_radius_m = 0.1;  // friction torque mu N r (jaws shaped to the cube corners)
  double tip_stiffness = 4000.0, tip_damping = 20.0;
  // Cube (its edge is the cell model's), holder and table.
  double cube_mass_kg = 0.1;
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();  // initial; default: cell home
  bool use_cell_home = true;
  double holder_stiffness = 1000.0, holder_damping = 20.0;
  double holder_release_m = 0.012;  // pulled farther than this from home, the holder lets go
  double table_height_m = 0.8;
  // Face layer on the +face_axis side of the cube.
  Eigen::Vector3d face_axis_cube = Eigen::Vector3d::UnitX();
  double layer_inertia = 2e-4;  // kg m^2
  double breakaway_torque_nm = 0.4;
  double kinetic_torque_nm = 0.25;
  double detent_torque_nm = 0.15;  // -k sin(4 theta)
  int jammed_turns = 0;            // this many first turns jam (until a reverse wiggle)
  bool jam_permanent = false;      // the jam never clears
  double jam_torque_nm = 6.0;
  double wiggle_clear_torque_nm = 0.4;  // reverse torque that frees a (non-permanent) jam
  // Faults.
  std::array<Eigen::Isometry3d, 2> base_error{Eigen::Isometry3d::Identity(),
                                              Eigen::Isometry3d::Identity()};
  std::array<effector::Wrench, 2> ft_bias{};
  double ft_noise_force_n = 0.0, ft_noise_torque_nm = 0.0;
  std::array<bool, 2> gripper_stuck{false, false};  // jaws cannot open
  bool cube_visible = true;
  unsigned seed = 1;
};

class PlantCell final : public effector::CellHardware {
 public:
  PlantCell(robot::CellModel cell, PlantConfig config = {});

  // CellHardware.
  [[nodiscard]] double servo_period_s() const override { return config_.servo_period_s; }
  [[nodiscard]] double time_s() const override { return time_; }
  [[nodiscard]] const effector::ArmSensors& read(Arm arm) const override {
    return sensors_[index(arm)];
  }
  void write(Arm arm, const effector::ArmCommand& command) override;
  void step() override;
  [[nodiscard]] std::vector<effector::CameraInfo> cameras() const override;
  effector::Image capture(std::string_view camera,
                          effector::CameraInfo* info_out = nullptr) override;

  // Set-up and ground truth (tests only: skills must use the sensors).
  void set_joint_positions(Arm arm, const JointVector& q);  // at rest, command held there
  void set_gripper_width(Arm arm, double width_m);
  void place_cube(const Eigen::Vector3d& p_world);  // the holder re-centres there
  void knock_out(Arm arm);                          // the cube is torn from this gripper
  // The pads jump off the cube (a slip): the jaws open by `open_m` and their servo is off for
  // `for_s`; the cube stays where it is (the other hand holds it).
  void slip(Arm arm, double open_m, double for_s);
  [[nodiscard]] Eigen::Isometry3d T_world_cube() const;
  [[nodiscard]] double face_angle_rad() const { return theta_; }
  [[nodiscard]] int quarter_turns() const;
  [[nodiscard]] bool holding(Arm arm) const { return grips_[index(arm)].attached; }
  [[nodiscard]] bool jammed() const { return jam_active_; }
  [[nodiscard]] Eigen::Isometry3d T_world_tool(Arm arm) const;
  [[nodiscard]] const robot::CellModel& cell() const { return cell_; }
  [[nodiscard]] const robot::ArmKinematics& kinematics(Arm arm) const { return kin_[index(arm)]; }
  [[nodiscard]] const PlantConfig& config() const { return config_; }
  // Contact wrench on each tool (world frame, at the tool point), for tests and plots.
  [[nodiscard]] const effector::Wrench& contact_wrench(Arm arm) const {
    return contact_[index(arm)];
  }

 private:
  struct Grip {
    bool attached = false;
    bool on_face = false;
    Eigen::Vector3d anchor_cube =
        Eigen::Vector3d::Zero();  // anchor point in the cube (layer) frame
    Eigen::Matrix3d R_anchor_tool = Eigen::Matrix3d::Identity();  // tool orientation in that frame
  };
  struct ArmState {
    JointVector q = JointVector::Zero(), qd = JointVector::Zero(), effort = JointVector::Zero();
    JointVector qdd = JointVector::Zero();  // of the last step (the wrist reads the gripper's m a)
    double width = 0.09, width_rate = 0.0, actuator_force = 0.0;
    std::array<double, 2> pad_force{0.0, 0.0};
    effector::ArmCommand command;
  };

  void substep(double h);
  [[nodiscard]] Eigen::Matrix3d R_world_layer(bool on_face) const;
  [[nodiscard]] Eigen::Isometry3d T_world_base_true(int a) const;
  void update_sensors();

  robot::CellModel cell_;
  PlantConfig config_;
  std::array<robot::ArmKinematics, 2> kin_;
  std::array<ArmState, 2> arms_;
  std::array<Grip, 2> grips_;
  std::array<effector::ArmSensors, 2> sensors_;
  std::array<effector::Wrench, 2> contact_;  // on the tool, world frame, about the tool point
  Eigen::Vector3d cube_p_ = Eigen::Vector3d::Zero(), cube_v_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cube_R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d holder_p_ = Eigen::Vector3d::Zero();
  bool holder_engaged_ = true;
  double theta_ = 0.0, theta_rate_ = 0.0;
  bool jam_active_ = false;
  double jam_direction_ = 1.0;
  int turns_started_ = 0;
  bool turn_in_progress_ = false;
  double time_ = 0.0;
  long long steps_ = 0;
  std::array<double, 2> slip_until_s_{};  // the jaw servo is off until then (slip())
  std::mt19937 rng_;
};

}  // namespace bimanip::plant
