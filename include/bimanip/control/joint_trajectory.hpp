#pragma once
// Straight line in joint space, time-scaled by per-joint trapezoidal profiles stretched so that
// all joints start and finish together (synchronized), respecting each joint's limits.

#include <array>

#include "bimanip/control/trapezoidal_profile.hpp"
#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_model.hpp"

namespace bimanip::control {

using effector::JointVector;

struct JointSample {
  JointVector position = JointVector::Zero();
  JointVector velocity = JointVector::Zero();
  JointVector acceleration = JointVector::Zero();
};

// The arm's joint velocity and acceleration limits (config/cell.yaml), each times `scale`: what
// the controller's joint motions run at, and what the planner's estimate of them assumes.
struct JointLimits {
  JointVector velocity = JointVector::Zero(), acceleration = JointVector::Zero();
};
[[nodiscard]] JointLimits scaled_joint_limits(const robot::ArmModel& arm, double scale);

class JointTrajectory {
 public:
  JointTrajectory() = default;
  // Throws std::invalid_argument naming the joint whose limit is not positive.
  JointTrajectory(const JointVector& start, const JointVector& goal,
                  const JointVector& max_velocity, const JointVector& max_acceleration);

  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] JointSample sample(double t) const;
  [[nodiscard]] const JointVector& goal() const { return goal_; }

 private:
  JointVector start_ = JointVector::Zero();
  JointVector goal_ = JointVector::Zero();
  JointVector sign_ = JointVector::Zero();
  std::array<TrapezoidalProfile, effector::kArmDof> profiles_{};
  double duration_ = 0.0;
};

}  // namespace bimanip::control
