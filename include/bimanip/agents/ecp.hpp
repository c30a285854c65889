#pragma once
// ECP, the effector control process of one arm: builds the library skills the MP names (with
// their parameters) and runs them, one at a time,
// through skill::Executor over the arm's signals (skill::library::CellIo), one macro-step per tick,
// and reports how each ended. It never steps the hardware: in lock-step the EDP does that after
// every ECP has run its macro-step.

#include <memory>
#include <optional>

#include "bimanip/agents/event_log.hpp"
#include "bimanip/agents/mailbox.hpp"
#include "bimanip/agents/messages.hpp"
#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::agents {

class Ecp {
 public:
  Ecp(Arm arm, skill::library::CellIo& io, EventLog& log, int servo_steps_per_macro);
  ~Ecp();
  Ecp(const Ecp&) = delete;
  Ecp& operator=(const Ecp&) = delete;

  Mailbox<SkillCommand> commands;
  Mailbox<HaltCommand> halts;

  // One macro-step: start a queued skill if idle, step the running one, report its end.
  void tick(double t_s, Mailbox<SkillReport>& reports);

  [[nodiscard]] bool busy() const { return running_ != nullptr; }
  [[nodiscard]] Arm arm() const { return arm_; }
  [[nodiscard]] const std::string& process_name() const { return name_; }

 private:
  struct Running;
  // Builds the command's skill and starts it; false (and a failure report) if it cannot be built.
  bool start(SkillCommand command, double t_s, Mailbox<SkillReport>& reports);
  void finish(double t_s, Mailbox<SkillReport>& reports);

  Arm arm_;
  std::string name_;
  skill::library::CellIo* io_;
  EventLog* log_;
  int servo_steps_;
  std::unique_ptr<Running> running_;
};

}  // namespace bimanip::agents
