#include "bimanip/agents/event_log.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

namespace bimanip::agents {
namespace {

// Times rounded to the microsecond: the log is compared across runs, and sim time is a sum of
// servo periods.
double stamp(double t) { return std::round(t * 1e6) / 1e6; }

}  // namespace

void EventLog::record(double t_s, const std::string& process, const std::string& event,
                      const nlohmann::json& fields) {
  nlohmann::json j = {{"t", stamp(t_s)}, {"process", process}, {"event", event}};
  for (const auto& [k, v] : fields.items()) j[k] = v;
  lines_.push_back(j.dump());
  if (out_ != nullptr) *out_ << lines_.back() << '\n' << std::flush;
}

void EventLog::record_skill_event(const std::string& process, double t0_s,
                                  const skill::TraceEvent& e) {
  nlohmann::json f = {{"path", e.path}, {"mode", e.mode}};
  if (!e.to.empty()) f["to"] = e.to;
  if (!e.edge.empty()) f["edge"] = e.edge;
  if (!e.guard.empty()) f["guard"] = e.guard;
  if (!e.message.empty()) f["message"] = e.message;
  if (!e.values.empty()) {
    nlohmann::json v = nlohmann::json::object();
    for (const auto& [name, value] : e.values) v[name] = value;
    f["values"] = v;
  }
  record(t0_s + e.t, process, std::string(skill::to_string(e.kind)), f);
}

}  // namespace bimanip::agents
