#pragma once
// Where a run's robot time goes: every executed skill's duration, added up by skill name, and
// how much of the time both arms had a skill running at once. Fed every phase's outcome; what
// `summary.json` reports as `time_by_skill` and `bench run` tabulates (issue 17: the planner's
// time model is calibrated against these figures).

#include <map>
#include <string>

#include "bimanip/agents/task.hpp"
#include "bimanip/effector/per_arm.hpp"

namespace bimanip::agents {

struct SkillTime {
  int count = 0;
  double arm_s = 0.0;  // summed over the skills of that name, each arm's own time
};

class SkillTimes {
 public:
  void add(const PhaseOutcome& outcome);

  [[nodiscard]] const std::map<std::string, SkillTime>& by_skill() const { return by_skill_; }
  // Phases' time with skills of both arms running (each phase's overlap of its two arms).
  [[nodiscard]] double both_arms_s() const { return both_arms_s_; }
  [[nodiscard]] double phases_s() const { return phases_s_; }  // the phases' time, summed

 private:
  std::map<std::string, SkillTime> by_skill_;
  double both_arms_s_ = 0.0, phases_s_ = 0.0;
};

}  // namespace bimanip::agents
