#include "bimanip/task/motion_time_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "named_numbers.hpp"

namespace bimanip::task {

MotionTimes load_motion_times(const YAML::Node& section) {
  MotionTimes t;
  read_named_numbers(
      section, "planner.times", "planner: expected a map of times",
      {{"gripper_open_s", &t.gripper_open_s},
       {"gripper_close_s", &t.gripper_close_s},
       {"approach_s", &t.approach_s},
       {"retract_s", &t.retract_s},
       {"slide_s", &t.slide_s},
       {"turn_overhead_s", &t.turn_overhead_s},
       {"turn_speed_scale", &t.turn_speed_scale}},
      [](const std::string&, double v) { return v > 0.0; }, "must be positive");
  if (t.turn_speed_scale > 1.0)
    throw std::invalid_argument("planner.turn_speed_scale: must be at most 1");
  return t;
}

double trapezoid_time(double distance, double v, double a) {
  const double d = std::abs(distance);
  if (d <= v * v / a) return 2.0 * std::sqrt(d / a);  // triangular profile: v never reached
  return d / v + v / a;
}

MotionTimeModel::MotionTimeModel(const std::array<robot::ArmModel, 2>& arms, MotionTimes times)
    : times_(times) {
  for (const effector::Arm arm : effector::kArms) {
    const auto& joints = arms[static_cast<std::size_t>(index(arm))].joints;
    if (joints.size() != 6)
      throw std::invalid_argument("arm " + std::to_string(index(arm) + 1) +
                                  ": the planner needs 6 joints, got " +
                                  std::to_string(joints.size()));
    for (const auto& j : joints) {
      if (!(j.max_velocity_radps > 0.0) || !(j.max_acceleration_radps2 > 0.0))
        throw std::invalid_argument("joint " + j.name +
                                    ": velocity and acceleration limits must be positive");
      limits_[arm].push_back({j.max_velocity_radps, j.max_acceleration_radps2});
    }
  }
}

double MotionTimeModel::joint_motion_s(effector::Arm arm, const robot::JointVector& q0,
                                       const robot::JointVector& q1) const {
  const auto& lim = limits_[arm];
  double t = 0.0;
  for (int i = 0; i < 6; ++i) {
    const auto& l = lim[static_cast<std::size_t>(i)];
    t = std::max(t, trapezoid_time(q1[i] - q0[i], l.velocity, l.acceleration));
  }
  return t;
}

double MotionTimeModel::turn_s(effector::Arm arm, const robot::JointVector& q0,
                               const robot::JointVector& q1) const {
  const auto& lim = limits_[arm];
  double t = 0.0;
  for (int i = 0; i < 6; ++i) {
    const auto& l = lim[static_cast<std::size_t>(i)];
    t = std::max(t, trapezoid_time(q1[i] - q0[i], l.velocity * times_.turn_speed_scale,
                                   l.acceleration * times_.turn_speed_scale));
  }
  return t + times_.turn_overhead_s;
}

double MotionTimeModel::full_regrasp_s(effector::Arm arm, const robot::JointVector& q0,
                                       const robot::JointVector& q1) const {
  return times_.gripper_open_s + times_.retract_s + joint_motion_s(arm, q0, q1) +
         times_.approach_s + times_.gripper_close_s;
}

double MotionTimeModel::slide_s(effector::Arm arm, const robot::JointVector& q0,
                                const robot::JointVector& q1) const {
  return times_.gripper_open_s + std::max(times_.slide_s, joint_motion_s(arm, q0, q1)) +
         times_.gripper_close_s;
}

}  // namespace bimanip::task
