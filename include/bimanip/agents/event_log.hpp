#pragma once
// The run's event log: every process event (stage, phase, skill start and end, sensing) and every
// automaton event of the skills (mode entry and exit, fired edge with its guard), one JSON object
// per line, stamped with sim time. Kept in memory (tests compare logs) and optionally streamed to
// a file, flushed per line so a crashed or failed run keeps what happened.

#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "bimanip/skill/trace.hpp"

namespace bimanip::agents {

class EventLog {
 public:
  // `process`: "mp", "ecp1", "ecp2", "vsp", "edp"; `event`: "stage", "phase", "skill_start", ...
  void record(double t_s, const std::string& process, const std::string& event,
              const nlohmann::json& fields);
  // An automaton event of a skill run by `process`, its time shifted by `t0_s` (the executor
  // counts from the skill's start).
  void record_skill_event(const std::string& process, double t0_s, const skill::TraceEvent& e);

  void stream_to(std::ostream* out) { out_ = out; }
  [[nodiscard]] const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
  std::ostream* out_ = nullptr;
};

}  // namespace bimanip::agents
