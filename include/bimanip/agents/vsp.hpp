#pragma once
// VSP, the virtual sensor process: takes sensing commands (which camera, which vision job),
// captures the image through the EDP and posts the job's typed result. Capturing does not advance
// sim time, so a reading is available to the MP on the next macro-step.

#include "bimanip/agents/edp.hpp"
#include "bimanip/agents/event_log.hpp"
#include "bimanip/agents/mailbox.hpp"
#include "bimanip/agents/messages.hpp"

namespace bimanip::agents {

class Vsp {
 public:
  Vsp(Edp& edp, EventLog& log) : edp_(&edp), log_(&log) {}

  Mailbox<SenseCommand> commands;
  void tick(double t_s, Mailbox<SenseReport>& reports);

 private:
  Edp* edp_;
  EventLog* log_;
};

}  // namespace bimanip::agents
