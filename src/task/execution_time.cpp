#include "bimanip/task/execution_time.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bimanip/control/joint_path_trajectory.hpp"
#include "named_numbers.hpp"

namespace bimanip::task {

ExecutionTimes load_execution_times(const YAML::Node& section) {
  ExecutionTimes t;
  read_named_numbers(
      section, "planner.execution_times", "planner.execution_times: expected a map",
      {{"reach_s", &t.reach_s},
       {"grasp_s", &t.grasp_s},
       {"release_s", &t.release_s},
       {"turn_s", &t.turn_s},
       {"post_lift_s", &t.post_lift_s},
       {"transfer_s", &t.transfer_s},
       {"joint_speed_scale", &t.joint_speed_scale}},
      [](const std::string& key, double v) {
        return key == "joint_speed_scale" ? v > 0.0 && v <= 1.0 : v >= 0.0;
      },
      "out of range (seconds at least 0, joint_speed_scale in (0, 1])");
  return t;
}

ExecutionEstimate estimate_execution(const std::array<robot::ArmModel, 2>& arms,
                                     const std::vector<SkillStep>& steps,
                                     const effector::PerArm<JointVector>& start,
                                     const ExecutionTimes& times) {
  const effector::PerArm<control::JointLimits> limits{
      control::scaled_joint_limits(arms[0], times.joint_speed_scale),
      control::scaled_joint_limits(arms[1], times.joint_speed_scale)};
  effector::PerArm<JointVector> q = start;
  // The joint motion from where the arm is through the via-points, the arm left at the last.
  // A carry comes straight down onto a support (the Move skill's `place`).
  const auto motion = [&](effector::Arm a, const std::vector<JointVector>& via,
                          bool places = false) {
    if (via.empty()) return 0.0;
    const double t =
        control::joint_path_from(q[a], via, limits[a], {.exact_last_segment = places}).duration();
    q[a] = via.back();
    return t;
  };
  ExecutionEstimate e;
  const SkillStep* carry = nullptr;  // the step before, if a carry
  double carry_s = 0.0;
  for (const SkillStep& s : steps) {
    double t = 0.0;
    switch (s.skill) {
      case SkillKind::Reach: {
        const bool during =
            times.routes_during_carry && carry != nullptr && carry->arm != s.arm && !s.via.empty();
        const double route = motion(s.arm, s.via);
        t = (during ? std::max(0.0, route - carry_s) : route) + times.reach_s;
        q[s.arm] = s.q_target;
        break;
      }
      case SkillKind::Grasp:
        t = times.grasp_s;
        break;
      case SkillKind::Release:
        q[s.arm] = s.q_target;  // the retreat, 6 cm along the approach, is in release_s
        t = times.release_s + motion(s.arm, s.via);
        break;
      case SkillKind::Transfer:
        t = motion(s.arm, s.via, s.supported) + times.transfer_s;
        q[s.arm] = s.q_target;
        break;
      case SkillKind::Turn:  // a half turn runs as two quarter-turn skills
        t = times.turn_s * std::max(1.0, std::round(std::abs(s.angle_rad) / (M_PI / 2))) +
            (lifts_off_support(s) ? times.post_lift_s : 0.0);
        q[s.arm] = s.q_target;
        break;
    }
    carry = s.skill == SkillKind::Transfer ? &s : nullptr;
    carry_s = t;
    e.by_skill_s[s.skill] += t;
    e.total_s += t;
  }
  return e;
}

}  // namespace bimanip::task
