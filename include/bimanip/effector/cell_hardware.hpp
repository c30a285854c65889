#pragma once
// The effector/sensor contract of a two-arm cell: what a driver (EDP) offers to the layers above.
// The MuJoCo cell (sim/) implements it; a real robot driver would too. Nothing above this
// interface knows which one it talks to. Joint-level, as ros2_control's hardware interfaces:
// control programs (control/) turn Cartesian and force goals into these joint commands.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bimanip::effector {

inline constexpr int kArmDof = 6;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;

// Arms 1 and 2 of the paper (F_b1, F_b2).
enum class Arm : std::uint8_t { A1 = 0, A2 = 1 };
inline constexpr std::array<Arm, 2> kArms{Arm::A1, Arm::A2};
inline int index(Arm arm) { return static_cast<int>(arm); }
inline std::string_view name(Arm arm) { return arm == Arm::A1 ? "arm1" : "arm2"; }

// A force/torque pair, SI units. Wrist readings are expressed in the sensor frame F_s.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

struct JointState {
  JointVector position = JointVector::Zero();  // rad
  JointVector velocity = JointVector::Zero();  // rad/s
  JointVector effort = JointVector::Zero();    // N m, actuator torque
};

// Parallel-jaw gripper; jaw 0 and jaw 1 each carry a tactile pad.
struct GripperState {
  double width_m = 0.0;      // distance between the jaws (apex to apex for V-grooved jaws)
  double velocity_mps = 0.0; // rate of change of width
  double force_n = 0.0;      // grip force the actuator applies
  std::array<bool, 2> jaw_contact{false, false};        // tactile: pad touches something
  std::array<double, 2> jaw_normal_force_n{0.0, 0.0};   // tactile: summed normal force per pad
};

// Everything one arm's sensors report in one servo cycle.
struct ArmSensors {
  JointState joints;
  // Raw wrist F/T in F_s, bias and gravity not compensated: the wrench the tool side (gripper
  // and whatever it holds or touches) exerts on the sensor. At rest it is the gripper's weight;
  // after bias and gravity compensation it is the external wrench acting on the tool.
  Wrench wrist;
  GripperState gripper;
};

// What one arm is told to do in one servo cycle: joint position references with a velocity
// feed-forward, tracked by the driver's joint servo, and the gripper's width and force limit.
struct ArmCommand {
  JointVector position = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  double gripper_width_m = 0.09;
  double gripper_max_force_n = 40.0;
};

// Pinhole camera, no distortion; pixel (u, v) from the top-left corner, integer (u, v) the centre
// of column u, row v (OpenCV's convention: the image spans -0.5 .. width - 0.5).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// Camera frame F_c: x right, y down, z along the optical axis (OpenCV's convention).
struct CameraInfo {
  std::string name;  // "global", "arm1_eye", "arm2_eye"
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

// 8-bit RGB, row-major, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

// The driver side of a two-arm cell. One call to step() advances one servo period.
class CellHardware {
 public:
  virtual ~CellHardware() = default;

  [[nodiscard]] virtual double servo_period_s() const = 0;  // 0.002 for the IRp-6 cell
  [[nodiscard]] virtual double time_s() const = 0;          // the cell's clock
  [[nodiscard]] virtual const ArmSensors& read(Arm arm) const = 0;
  virtual void write(Arm arm, const ArmCommand& command) = 0;
  virtual void step() = 0;

  [[nodiscard]] virtual std::vector<CameraInfo> cameras() const = 0;
  // Camera poses of eye-in-hand cameras move with the arm: CameraInfo is read at capture time.
  virtual Image capture(std::string_view camera, CameraInfo* info_out = nullptr) = 0;
};

}  // namespace bimanip::effector
