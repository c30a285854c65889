#pragma once
// The processes wired together and run in deterministic lock-step on sim time. Each macro-step:
// the MP reads the replies of the last step and dispatches; each ECP runs one macro-step of its
// skill; the VSP serves its sensing commands; the EDP advances the cell by the macro-step's servo
// periods. One thread, a fixed order, no wall clock in the loop: a seed reproduces the run and its
// event log (the optional wall-time budget only ends a run that would hang).

#include <array>
#include <memory>

#include "bimanip/agents/ecp.hpp"
#include "bimanip/agents/edp.hpp"
#include "bimanip/agents/event_log.hpp"
#include "bimanip/agents/mp.hpp"
#include "bimanip/agents/vsp.hpp"

namespace bimanip::agents {

struct LockStepOptions {
  int servo_steps_per_macro = 10;  // 10 x 2 ms = the skills' 20 ms macro-step
  double max_sim_time_s = 600.0;   // the run fails past this
  double max_wall_time_s = 0.0;    // and past this much wall time, if positive (a hang's guard)
};

class LockStep {
 public:
  // `io` must be initialized (controllers holding, F/T tared) before run().
  LockStep(skill::library::CellIo& io, Task& task, LockStepOptions options = {});

  // Runs until the task ends or the budget is spent.
  const MpResult& run();

  EventLog& log() { return log_; }
  Edp& edp() { return edp_; }
  [[nodiscard]] long long macro_steps() const { return macro_steps_; }

 private:
  LockStepOptions options_;
  EventLog log_;
  Edp edp_;
  Vsp vsp_;
  std::array<std::unique_ptr<Ecp>, 2> ecps_;
  Mp mp_;
  long long macro_steps_ = 0;
};

}  // namespace bimanip::agents
