#include "bimanip/control/joint_trajectory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bimanip::control {

JointLimits scaled_joint_limits(const robot::ArmModel& arm, double scale) {
  JointLimits l;
  for (int j = 0; j < effector::kArmDof; ++j) {
    const robot::JointModel& m = arm.joints[static_cast<std::size_t>(j)];
    l.velocity[j] = scale * m.max_velocity_radps;
    l.acceleration[j] = scale * m.max_acceleration_radps2;
  }
  return l;
}

JointTrajectory::JointTrajectory(const JointVector& start, const JointVector& goal,
                                 const JointVector& max_velocity,
                                 const JointVector& max_acceleration)
    : start_(start), goal_(goal) {
  if (!start.allFinite() || !goal.allFinite())
    throw std::invalid_argument("joint trajectory: start or goal is not finite");
  for (int j = 0; j < effector::kArmDof; ++j) {
    if (!(max_velocity[j] > 0.0) || !(max_acceleration[j] > 0.0)) {
      throw std::invalid_argument("joint trajectory: joint" + std::to_string(j + 1) +
                                  " needs positive velocity and acceleration limits");
    }
    const double d = goal[j] - start[j];
    sign_[j] = d < 0.0 ? -1.0 : 1.0;
    profiles_[j] = TrapezoidalProfile(std::abs(d), max_velocity[j], max_acceleration[j]);
    duration_ = std::max(duration_, profiles_[j].duration());
  }
  for (auto& p : profiles_) p = p.stretched(duration_);
}

JointSample JointTrajectory::sample(double t) const {
  JointSample out;
  for (int j = 0; j < effector::kArmDof; ++j) {
    const ProfileSample s = profiles_[j].sample(t);
    out.position[j] = start_[j] + sign_[j] * s.s;
    out.velocity[j] = sign_[j] * s.v;
    out.acceleration[j] = sign_[j] * s.a;
  }
  if (t >= duration_) out.position = goal_;
  return out;
}

}  // namespace bimanip::control
