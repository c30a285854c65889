#pragma once
// Introspection of a run: every mode entry and exit, every fired edge (with the guard and the
// values it read), halts and outcomes, stamped with sim time. Sinks: JSON lines, or memory.

#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bimanip::skill {

using NamedValues = std::vector<std::pair<std::string, std::string>>;

// Why a run failed; `inner` is the cause one level down (a failed nested skill).
struct FailureCause {
  double t = 0.0;
  std::string path;  // automaton path, "task/turn_phase/arm2.turn"
  std::string mode;
  std::string kind;  // "edge", "invariant", "region", "zeno", "init"
  std::string what;  // guard or invariant name
  std::string text;  // the predicate in words
  NamedValues values;
  std::shared_ptr<const FailureCause> inner;
  // "t=1.234 turn:rotate edge 'jammed' [|arm2/wrist/tz| > 2.4 Nm] with arm2/wrist/tz=2.5 Nm"
  // then one indented line per inner level.
  [[nodiscard]] std::string to_string() const;
  [[nodiscard]] const FailureCause& root_cause() const {
    return inner ? inner->root_cause() : *this;
  }
};

struct TraceEvent {
  enum class Kind { Enter, Exit, Edge, Halt, Outcome };
  Kind kind = Kind::Enter;
  double t = 0.0;
  std::string path;   // automaton path
  std::string mode;   // mode entered/left, edge source
  std::string to;     // edge target; outcome status
  std::string edge;   // edge (guard) name
  std::string guard;  // guard text
  NamedValues values;
  std::string message;
};
std::string_view to_string(TraceEvent::Kind kind);

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void record(const TraceEvent& event) = 0;
};

// One JSON object per line: {"t":..,"event":"edge","path":..,"from":..,"to":..,...}.
class JsonLinesTrace final : public TraceSink {
 public:
  explicit JsonLinesTrace(std::ostream& out) : out_(out) {}
  void record(const TraceEvent& event) override;

 private:
  std::ostream& out_;
};

class MemoryTrace final : public TraceSink {
 public:
  void record(const TraceEvent& event) override { events_.push_back(event); }
  [[nodiscard]] const std::vector<TraceEvent>& events() const { return events_; }
  // Edges fired, as "path:from->to" (for tests and coverage).
  [[nodiscard]] std::vector<std::string> fired_edges() const;

 private:
  std::vector<TraceEvent> events_;
};

// Fans one event out to several sinks.
class TeeTrace final : public TraceSink {
 public:
  explicit TeeTrace(std::vector<TraceSink*> sinks) : sinks_(std::move(sinks)) {}
  void record(const TraceEvent& event) override {
    for (TraceSink* s : sinks_) s->record(event);
  }

 private:
  std::vector<TraceSink*> sinks_;
};

std::string to_json_line(const TraceEvent& event);
// A readable account: one line per edge, halt and outcome (entries and exits folded in).
std::string summarize(const std::vector<TraceEvent>& events);

}  // namespace bimanip::skill
