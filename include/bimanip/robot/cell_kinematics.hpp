#pragma once
// The two-arm cell as one object: each arm's kinematics placed in the world, the named frames
// of the paper's Fig. 3 and the capsule model used for collision checks.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/capsule.hpp"

namespace bimanip::robot {

// Every pose of one arm at q, in the world frame F_w.
struct ArmFrames {
  Eigen::Isometry3d T_world_base;    // F_b
  Eigen::Isometry3d T_world_flange;  // last joint's frame
  Eigen::Isometry3d T_world_sensor;  // F_s, wrist F/T sensor
  Eigen::Isometry3d T_world_tool;    // F_e, jaw centre
  Eigen::Isometry3d T_world_camera;  // F_c, eye-in-hand camera
};

// The capsule model of one arm: link segments between consecutive joint origins, the gripper
// body from the flange to the jaws, and the two jaws at the given opening.
struct ArmCapsules {
  static constexpr int kMax = 9;
  std::array<Capsule, kMax> capsules;
  std::array<const char*, kMax> names{};  // "joint3 link", "gripper", "jaw0", "jaw1"
  int count = 0;
  int first_jaw = 0;  // capsules[first_jaw], [first_jaw + 1] are the jaws
};

class CellKinematics {
 public:
  static constexpr double kJawRadius = 0.006;  // jaw finger modelled as a 12 mm thick capsule

  explicit CellKinematics(CellModel cell);

  [[nodiscard]] const CellModel& model() const { return cell_; }
  [[nodiscard]] const ArmKinematics& arm(int i) const { return arms_[std::size_t(i)]; }
  [[nodiscard]] const Eigen::Isometry3d& T_world_base(int i) const {
    return cell_.T_world_base[std::size_t(i)];
  }

  [[nodiscard]] ArmFrames frames(int i, const JointVector& q) const;
  [[nodiscard]] Eigen::Isometry3d T_world_tool(int i, const JointVector& q) const;
  // The tool pose arm i must reach, in its own base frame, for a tool pose in the world.
  [[nodiscard]] Eigen::Isometry3d T_base_tool_for(int i,
                                                  const Eigen::Isometry3d& T_world_tool) const;

  [[nodiscard]] ArmCapsules capsules(int i, const JointVector& q, double jaw_opening_m) const;

 private:
  CellModel cell_;
  std::array<ArmKinematics, 2> arms_;
  std::array<std::array<std::string, 6>, 2> link_names_;
};

}  // namespace bimanip::robot
