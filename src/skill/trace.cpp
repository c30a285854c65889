#include "bimanip/skill/trace.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>

namespace bimanip::skill {

namespace {
std::string values_text(const NamedValues& values) {
  std::string out;
  for (const auto& [name, value] : values) {
    out += fmt::format("{}{}={}", out.empty() ? "" : ", ", name, value);
  }
  return out;
}
}  // namespace

std::string FailureCause::to_string() const {
  std::string line = fmt::format("t={:.3f} {}:{} {} '{}'", t, path, mode, kind, what);
  if (!text.empty()) line += fmt::format(" [{}]", text);
  if (!values.empty()) line += " with " + values_text(values);
  if (inner) line += "\n  because " + inner->to_string();
  return line;
}

std::string_view to_string(TraceEvent::Kind kind) {
  switch (kind) {
    case TraceEvent::Kind::Enter:
      return "enter";
    case TraceEvent::Kind::Exit:
      return "exit";
    case TraceEvent::Kind::Edge:
      return "edge";
    case TraceEvent::Kind::Halt:
      return "halt";
    case TraceEvent::Kind::Outcome:
      return "outcome";
  }
  return "?";
}

std::string to_json_line(const TraceEvent& e) {
  nlohmann::json j;
  j["t"] = e.t;
  j["event"] = to_string(e.kind);
  j["path"] = e.path;
  if (!e.mode.empty()) j[e.kind == TraceEvent::Kind::Edge ? "from" : "mode"] = e.mode;
  if (!e.to.empty()) j[e.kind == TraceEvent::Kind::Outcome ? "status" : "to"] = e.to;
  if (!e.edge.empty()) j["edge"] = e.edge;
  if (!e.guard.empty()) j["guard"] = e.guard;
  if (!e.values.empty()) {
    nlohmann::json v = nlohmann::json::object();
    for (const auto& [name, value] : e.values) v[name] = value;
    j["values"] = v;
  }
  if (!e.message.empty()) j["message"] = e.message;
  return j.dump();
}

void JsonLinesTrace::record(const TraceEvent& event) { out_ << to_json_line(event) << '\n'; }

std::vector<std::string> MemoryTrace::fired_edges() const {
  std::vector<std::string> out;
  for (const TraceEvent& e : events_) {
    if (e.kind == TraceEvent::Kind::Edge)
      out.push_back(fmt::format("{}:{}->{}", e.path, e.mode, e.to));
  }
  return out;
}

std::string summarize(const std::vector<TraceEvent>& events) {
  std::string out;
  for (const TraceEvent& e : events) {
    switch (e.kind) {
      case TraceEvent::Kind::Edge:
        out += fmt::format("{:8.3f}  {}: {} -> {}  [{}: {}]", e.t, e.path, e.mode, e.to, e.edge,
                           e.guard);
        if (!e.values.empty()) out += " with " + values_text(e.values);
        out += '\n';
        break;
      case TraceEvent::Kind::Halt:
        out += fmt::format("{:8.3f}  {}: halt in {}{}\n", e.t, e.path, e.mode,
                           e.message.empty() ? "" : " (" + e.message + ")");
        break;
      case TraceEvent::Kind::Outcome:
        out += fmt::format("{:8.3f}  {}: {} in {}{}\n", e.t, e.path, e.to, e.mode,
                           e.message.empty() ? "" : ": " + e.message);
        break;
      case TraceEvent::Kind::Enter:
      case TraceEvent::Kind::Exit:
        break;
    }
  }
  return out;
}

}  // namespace bimanip::skill
