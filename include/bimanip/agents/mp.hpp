#pragma once
// MP, the master process: runs a Task phase by phase. It dispatches a phase's skills to the ECPs
// of their arms and its sensing jobs to the VSP, waits for all of them (the barrier), then asks
// the task for the next phase. A failed skill halts the other arm's running skill (its halting
// path) and ends the run with the stage, the arm, the skill and the guard that fired.

#include <array>
#include <optional>
#include <string>

#include "bimanip/agents/ecp.hpp"
#include "bimanip/agents/event_log.hpp"
#include "bimanip/agents/task.hpp"
#include "bimanip/agents/vsp.hpp"

namespace bimanip::agents {

struct RunFailure {
  double t_s = 0.0;
  std::string stage, phase;
  std::string process;  // "ecp2", "mp" (a task check), ...
  std::string skill;
  std::string guard;  // the innermost guard or invariant, or the task's check
  std::string cause;  // in words, the whole chain
  [[nodiscard]] std::string to_string() const;
};

struct MpResult {
  bool finished = false;
  bool success = false;
  std::optional<RunFailure> failure;
  int phases_done = 0;
  int skills_done = 0;
};

class Mp {
 public:
  Mp(Task& task, EventLog& log) : task_(&task), log_(&log) {}

  Mailbox<SkillReport> skill_reports;
  Mailbox<SenseReport> sense_reports;

  void tick(double t_s, std::array<Ecp*, 2> ecps, Vsp& vsp);
  // Ends the run from outside the task: `guard` names why ("budget", "exception").
  void abort(double t_s, const std::string& guard, const std::string& why);

  [[nodiscard]] const MpResult& result() const { return result_; }
  [[nodiscard]] bool finished() const { return result_.finished; }

 private:
  void begin_next(double t_s, std::array<Ecp*, 2> ecps, Vsp& vsp);
  void collect(double t_s, std::array<Ecp*, 2> ecps);
  void fail(RunFailure f);

  Task* task_;
  EventLog* log_;
  MpResult result_;
  std::optional<PhaseOutcome> current_;
  std::optional<RunFailure> pending_failure_;  // waiting for the other arm to halt
  int outstanding_ = 0;
  int next_id_ = 1;
  bool started_ = false;
};

}  // namespace bimanip::agents
