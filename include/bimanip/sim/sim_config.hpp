#pragma once
// How the simulated cell is built and which faults it injects. Loaded from YAML; every field has
// a default, so an empty file is the nominal, fault-free cell. Unknown keys and bad values are
// rejected with the key's full path ("faults.ft.force_noise_n").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/sim/obstacle_box.hpp"

namespace bimanip::sim {

// The joint servo of the driver: PD on position with velocity feed-forward, plus gravity
// compensation from the driver's own model of the arm and gripper.
struct ServoConfig {
  std::array<double, effector::kArmDof> kp{30000, 30000, 30000, 2000, 2000, 2000};  // N m/rad
  std::array<double, effector::kArmDof> kd{200, 200, 200, 20, 20, 20};              // N m s/rad
  std::array<double, effector::kArmDof> armature{1.5, 1.5, 1.5, 0.1, 0.1, 0.1};     // kg m^2
  double gripper_kp = 4000.0;  // N/m on each jaw
  double gripper_kd = 40.0;    // N s/m
};

// Mechanical parameters of the Rubik's cube's layers.
struct CubeConfig {
  double breakaway_torque_nm = 0.6;   // lock torque a layer needs before it starts turning
  double detent_torque_nm = 0.08;     // peak of the -k sin(4 theta) detent
  double friction_torque_nm = 0.03;   // dry friction while turning
  double jam_probability = 0.0;       // chance that a turn jams as it starts
  int jammed_turns = 0;               // the first this many turn starts jam (deterministic)
  double jam_breakaway_factor = 6.0;  // a jammed layer needs this many times the break-away torque
  double mass_kg = 0.1;
  double size_error_m = 0.0;  // the real cube is this much larger than the model's cube_size_m
  bool on_pedestal = true;    // a fixed post under the cube's start pose holds it
  // The cube starts lying on the table (SimConfig::table) at T_world_cube, which must rest on it
  // on a face; the post (with on_pedestal) stands under the handling pose, where the cube goes.
  bool on_table = false;
  std::optional<Eigen::Isometry3d> T_world_cube;  // start pose; the model's home pose if unset
};

// The real base of `arm` is the model's one moved by this error (in the base frame).
struct BaseCalibrationError {
  effector::Arm arm = effector::Arm::A2;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw about x, y, z
};

// The real eye-in-hand camera of `arm` sits at the model's flange-to-camera transform moved by
// this error (in the camera frame): the hand-eye calibration is off.
struct HandEyeError {
  effector::Arm arm = effector::Arm::A1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
};

struct ForceTorqueFault {
  double force_noise_n = 0.0;  // standard deviation, per axis
  double torque_noise_nm = 0.0;
  Eigen::Vector3d force_bias_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_bias_nm = Eigen::Vector3d::Zero();
};

struct CameraFault {
  double noise_std = 0.0;    // Gaussian pixel noise, in 8-bit levels
  double light_scale = 1.0;  // scales every light's diffuse and ambient term
};

struct GripperFault {
  double friction_scale = 1.0;  // < 1 makes the jaws slip
};

struct Faults {
  BaseCalibrationError base_error;
  HandEyeError hand_eye;
  ForceTorqueFault ft;
  CameraFault camera;
  GripperFault gripper;
};

struct SimConfig {
  std::uint64_t seed = 1;
  double servo_period_s = 0.002;  // one step() = one servo period = one physics step
  int image_width = 640;
  int image_height = 480;
  double camera_fovy_rad = 0.7;  // vertical field of view of every camera
  double gripper_mass_kg = 1.2;  // housing, without the jaws
  double jaw_mass_kg = 0.1;      // each jaw
  double pad_friction = 1.2;     // jaw pad on cube, before the slip fault
  ServoConfig servo;
  CubeConfig cube;
  Faults faults;
  // Fixed boxes in the cell ("obstacle0", ...): the run's planning scene knows them too.
  std::vector<ObstacleBox> obstacles;
  // A table under the arms' workspace ("table"): like the post, a support the plans know (the
  // cube may rest on it), part of the world and of the planning scene. The global camera then
  // looks at the table instead of the handling pose.
  std::optional<ObstacleBox> table;
};

// The table a run with the cube on it uses unless the config gives one: 1.3 x 0.4 m, its top
// 0.75 m up, the post through its middle. From above, arm1 reaches the cube at x -0.6..-0.1 m,
// arm2 at 0.1..0.6 m (closed-form IK, any yaw): the 1.05 m from a column to the middle is out of
// either arm's reach from above. Lower and narrower, it keeps clear of the arms' forearms at their
// views of the handling pose (0.6 m wide and 0.8 m up, arm2's came within 13 mm of it).
ObstacleBox default_table();
// Where the cube's centre is when it rests on `table` (its top plus half the cube's edge).
double resting_height(const ObstacleBox& table, double cube_size_m);
// Throws std::invalid_argument naming `key` unless T_world_cube rests on the table on a face
// (centre within 1 mm of resting_height, a face within 1 degree of straight down) over its top.
void check_rests_on_table(const Eigen::Isometry3d& T_world_cube, const ObstacleBox& table,
                          double cube_size_m, const std::string& key);

// Parses YAML text onto `base`: each key the text names replaces base's value, every other value
// stays base's (an empty text is `base`); `source` names the text in error messages. A config and
// a faults file merge this way (`bimanip run --config C --faults F`).
SimConfig parse_sim_config(const std::string& yaml_text, const std::string& source = "sim config",
                           const SimConfig& base = {});
SimConfig load_sim_config(const std::string& path, const SimConfig& base = {});

}  // namespace bimanip::sim
