#include "bimanip/agents/skill_times.hpp"

#include <algorithm>

namespace bimanip::agents {

void SkillTimes::add(const PhaseOutcome& outcome) {
  phases_s_ += outcome.t_end_s - outcome.t_start_s;
  // Each arm's busy interval in the phase: from its first skill's start to its last one's end
  // (an arm's skills in one phase run back to back).
  effector::PerArm<double> begin{outcome.t_end_s, outcome.t_end_s};
  effector::PerArm<double> end{outcome.t_start_s, outcome.t_start_s};
  for (const SkillReport& k : outcome.skills) {
    SkillTime& t = by_skill_[k.skill];
    ++t.count;
    t.arm_s += k.t_end_s - k.t_start_s;
    begin[k.arm] = std::min(begin[k.arm], k.t_start_s);
    end[k.arm] = std::max(end[k.arm], k.t_end_s);
  }
  const double overlap =
      std::min(end[Arm::A1], end[Arm::A2]) - std::max(begin[Arm::A1], begin[Arm::A2]);
  both_arms_s_ += std::max(0.0, overlap);
}

}  // namespace bimanip::agents
