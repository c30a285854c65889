#pragma once
// What the MP runs: a task as a sequence of phases. A phase starts skills on one or both arms
// and sensing jobs together, and ends when every one of them has ended (the barrier where both
// arms must reach the phase's end). The task makes its next phase from how the last one ended,
// so a Localize result can shape the grasps that follow.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bimanip/agents/messages.hpp"

namespace bimanip::agents {

struct ArmSkill {
  Arm arm = Arm::A1;
  SkillCommand command;
};

struct Phase {
  std::string stage;  // the run's stage: "localize", "pick up", "turn 3/19", ...
  std::string name;   // what this phase does within it
  std::vector<ArmSkill> skills;
  std::vector<SenseCommand> senses;
};

struct PhaseOutcome {
  Phase phase;
  std::vector<SkillReport> skills;  // in completion order
  std::vector<SenseReport> senses;
  double t_start_s = 0.0, t_end_s = 0.0;
};

// Thrown by Task::next when a phase's outcome makes the task fail (a sensor reading that does
// not confirm a turn, a cube not found): names the stage and the check.
class TaskFailure : public std::runtime_error {
 public:
  TaskFailure(std::string stage, std::string check, const std::string& what)
      : std::runtime_error(what), stage_(std::move(stage)), check_(std::move(check)) {}
  [[nodiscard]] const std::string& stage() const { return stage_; }
  [[nodiscard]] const std::string& check() const { return check_; }

 private:
  std::string stage_, check_;
};

class Task {
 public:
  virtual ~Task() = default;
  // The next phase, given the last one's outcome (nullptr before the first); nullopt: done.
  // Only called when every skill of the last phase succeeded.
  virtual std::optional<Phase> next(const PhaseOutcome* last) = 0;
};

// A fixed list of phases.
class PhaseList final : public Task {
 public:
  explicit PhaseList(std::vector<Phase> phases) : phases_(std::move(phases)) {}
  std::optional<Phase> next(const PhaseOutcome*) override {
    if (next_ >= phases_.size()) return std::nullopt;
    return phases_[next_++];
  }

 private:
  std::vector<Phase> phases_;
  std::size_t next_ = 0;
};

}  // namespace bimanip::agents
