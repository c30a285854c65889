#pragma once
// The simulated two-arm cell: MuJoCo behind the CellHardware contract (the EDP of the paper).
// One step() is one servo period: the joint servos (PD + velocity feed-forward + gravity
// compensation) and the gripper servos compute their torques, the physics advances, the cube
// mechanism updates its layer locks, and the sensors are read. MuJoCo types stay in the pimpl.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {

// Ground truth for tests and benchmarks only: skills must use the sensors.
struct CubeTruth {
  cube::CubieCube state;                    // the discrete cube after all completed quarter turns
  std::string shown_facelets;               // the sticker colours the model displays (URFDLB)
  Eigen::Isometry3d T_world_cube;           // pose of the cube's core
  std::array<double, 6> layer_angle_rad{};  // per face (URFDLB), relative to its locked position
  int turning_face = -1;                    // face index of the layer now free to turn, or -1
  int completed_quarter_turns = 0;
  int jams = 0;  // how many turn starts jammed so far
};

// One contact of the last step, as MuJoCo has it (diagnosis only: a failed run lists what touched).
struct ContactTruth {
  std::string geom1, geom2;
  double distance_m = 0;  // negative: penetration
  double normal_force_n = 0;
};

class SimCell final : public effector::CellHardware {
 public:
  SimCell(const robot::CellModel& model, const SimConfig& config);
  ~SimCell() override;
  SimCell(const SimCell&) = delete;
  SimCell& operator=(const SimCell&) = delete;

  [[nodiscard]] double servo_period_s() const override;
  [[nodiscard]] double time_s() const override;
  [[nodiscard]] const effector::ArmSensors& read(effector::Arm arm) const override;
  void write(effector::Arm arm, const effector::ArmCommand& command) override;
  void step() override;

  [[nodiscard]] std::vector<effector::CameraInfo> cameras() const override;
  effector::Image capture(std::string_view camera,
                          effector::CameraInfo* info_out = nullptr) override;
  // An observer's view (a video's frames, not a sensor's image): camera at width x height, at
  // most the cameras' image size, without the camera faults' noise, so it never draws from the
  // noise generator the run's images use and watching a run cannot change it; `caption` is
  // written in its top left corner.
  effector::Image render(std::string_view camera, int width, int height,
                         const std::string& caption = {});

  // Puts the arm at q at rest, with its servo reference there too (set-up, not physics).
  void set_joint_positions(effector::Arm arm, const effector::JointVector& q);
  // Puts the cube at rest at `position`, its orientation kept (set-up, not physics: e.g. off
  // centre on its post, where a run's grasps can push it; the post stays under the start pose).
  void set_cube_position(const Eigen::Vector3d& position);
  // Applies face turns to the cube instantly (a scramble before a run).
  void scramble(std::span<const cube::FaceTurn> turns);

  [[nodiscard]] CubeTruth cube_truth() const;
  // The pose of arm's base the physics uses (the model's plus any calibration error).
  [[nodiscard]] Eigen::Isometry3d real_base_pose(effector::Arm arm) const;
  // MuJoCo's forward kinematics of the tool site, in the world frame.
  [[nodiscard]] Eigen::Isometry3d T_world_tool(effector::Arm arm) const;
  // Mass the wrist sensor carries when the gripper holds nothing (housing + jaws).
  [[nodiscard]] double gripper_mass_kg() const;
  // The wrench the empty gripper's weight exerts on the wrist sensor at the current pose (F_s,
  // the reading's convention): what a gravity compensation with a perfect model subtracts.
  [[nodiscard]] effector::Wrench gripper_gravity_wrench(effector::Arm arm) const;
  // MuJoCo's contact count and constraint rows of the last step (for benchmarks).
  [[nodiscard]] std::array<int, 2> contacts_and_constraints() const;
  // The last step's contacts (diagnosis only), strongest first; the cube's own layers excluded.
  [[nodiscard]] std::vector<ContactTruth> contacts() const;
  [[nodiscard]] const std::string& mjcf() const;
  // MuJoCo's whole position vector (replay and diagnosis: `bimanip run` records it), and the name
  // of each entry: the joint's for a 1-dof joint, "<joint>.<k>" for a free or ball joint's k-th.
  [[nodiscard]] std::span<const double> qpos() const;
  [[nodiscard]] std::vector<std::string> qpos_names() const;

  // Test hook: a torque about the layer's outward axis, added each step to the layer's rotor
  // (as if a gripper twisted it), while `hold_core` pins the cube's core where it is.
  void debug_twist_layer(cube::Face face, double torque_nm, bool hold_core = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bimanip::sim
