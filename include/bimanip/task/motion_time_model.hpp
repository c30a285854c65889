#pragma once
// How long the robot takes for each part of a plan, in seconds: joint motions as trapezoidal
// velocity profiles under the arm model's velocity and acceleration limits (the slowest joint
// decides), plus fixed times for the gripper and the guarded approach/retract moves.

#include <yaml-cpp/yaml.h>

#include <array>
#include <vector>

#include "bimanip/effector/per_arm.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/arm_model.hpp"

namespace bimanip::task {

// Measured on the executed skills (config/task.yaml says how).
struct MotionTimes {
  double gripper_open_s = 0.48;
  double gripper_close_s = 0.82;  // includes the force-controlled squeeze
  double approach_s = 1.86;       // transit, look, guarded approach to contact, insertion
  double retract_s = 0.39;        // move out along the approach line after opening
  double slide_s = 0.4;           // shifting one layer along the axis with the jaws open
  double turn_overhead_s = 0.56;  // compliant start/stop of a face turn (jams, settling)
  double turn_speed_scale = 0.5;  // fraction of the wrist's velocity limit used while turning
};

// Reads the `planner:` section (every key optional); unknown keys or non-positive values throw
// std::invalid_argument naming the key.
MotionTimes load_motion_times(const YAML::Node& planner_section);

// Minimum time to move one joint by `distance` from rest to rest under v and a limits.
double trapezoid_time(double distance, double max_velocity, double max_acceleration);

class MotionTimeModel {
 public:
  MotionTimeModel(const std::array<robot::ArmModel, 2>& arms, MotionTimes times);

  [[nodiscard]] const MotionTimes& times() const { return times_; }
  // Rest-to-rest joint motion of `arm` from q0 to q1: the slowest joint's trapezoid.
  [[nodiscard]] double joint_motion_s(effector::Arm arm, const robot::JointVector& q0,
                                      const robot::JointVector& q1) const;
  // A face turn: the wrist motion at the reduced turning speed plus the fixed overhead.
  [[nodiscard]] double turn_s(effector::Arm arm, const robot::JointVector& q0,
                              const robot::JointVector& q1) const;
  // Release, retract, move to the new grasp, approach, close.
  [[nodiscard]] double full_regrasp_s(effector::Arm arm, const robot::JointVector& q0,
                                      const robot::JointVector& q1) const;
  // Open, shift one layer along the axis, close.
  [[nodiscard]] double slide_s(effector::Arm arm, const robot::JointVector& q0,
                               const robot::JointVector& q1) const;

 private:
  struct JointLimits {
    double velocity, acceleration;
  };
  effector::PerArm<std::vector<JointLimits>> limits_;
  MotionTimes times_;
};

}  // namespace bimanip::task
