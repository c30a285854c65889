#pragma once
// A hybrid automaton H = (Q, X, f, Init, Dom, E, G, R), every element explicit:
//   Q     modes (Mode), each possibly running nested automata as concurrent regions;
//   X     the signals of a shared SignalSpace;
//   f     each mode's flow: the basic skill's control law, run once per macro-step;
//   Init  the initial mode and a predicate X must satisfy at start;
//   Dom   each mode's invariants (violated with no edge enabled = failure with a cause);
//   E, G, R  edges with a guard and an optional reset.
// The automaton is a stateless description (Drake's System); Executor holds the run (Context).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/skill/guard.hpp"
#include "bimanip/skill/signal.hpp"

namespace bimanip::skill {

enum class ModeKind : std::uint8_t { Normal, Success, Failure, Halted };
std::string_view to_string(ModeKind kind);

// What a flow sees in one macro-step.
struct FlowContext {
  State& x;
  double t = 0.0;             // sim time at the start of the macro-step
  double dt = 0.0;            // macro-step length
  double time_in_mode = 0.0;  // since entry
  bool entered = false;       // first macro-step in this mode (onStart)
};

struct Flow {
  std::string law;                // the control law in words, for summaries and exports
  std::vector<SignalRef> writes;  // what it writes into X (goals, commanded poses, variables)
  std::function<void(FlowContext&)> run;
};

struct Reset {
  std::string name;
  std::vector<SignalRef> writes;
  std::function<void(State&)> apply;
};

class Automaton;

struct Mode {
  std::string name;
  std::string description;
  ModeKind kind = ModeKind::Normal;
  std::optional<Flow> flow;
  std::vector<Guard> invariants;                          // Dom(q)
  std::vector<std::shared_ptr<const Automaton>> regions;  // nested automata run in this mode
  int halt_to = -1;  // first mode of this mode's halting path (-1: halting ends at once)
};

struct Edge {
  int from = -1;
  int to = -1;
  std::string name;
  Guard guard;
  std::optional<Reset> reset;
};

// One defect found by the static checks.
struct Diagnostic {
  enum class Kind { NoInitialMode, UnreachableMode, NoWayOut, MissingFailureExit, UnwrittenSignal };
  Kind kind;
  std::string automaton;
  std::string mode;  // empty for automaton-wide defects
  std::string message;
};
std::string_view to_string(Diagnostic::Kind kind);

class Automaton {
 public:
  Automaton(std::string name, std::shared_ptr<SignalSpace> space, std::string description = {});

  // Building. Mode names are unique; edges and halting paths refer to modes by name.
  Automaton& mode(const std::string& name, const std::string& description = {});
  Automaton& terminal(const std::string& name, ModeKind kind, const std::string& description = {});
  Automaton& flow(const std::string& mode, Flow flow);
  Automaton& invariant(const std::string& mode, Guard guard);
  Automaton& region(const std::string& mode, std::shared_ptr<const Automaton> child);
  Automaton& halt_path(const std::string& mode, const std::string& first_halt_mode);
  Automaton& edge(const std::string& from, const std::string& to, Guard guard,
                  std::optional<Reset> reset = std::nullopt);
  Automaton& initial(const std::string& mode, std::optional<Guard> init = std::nullopt);

  // Static checks: unreachable modes, modes with no way out, missing failure exits, guards that
  // read internal signals nobody writes (over this automaton and all nested ones).
  [[nodiscard]] std::vector<Diagnostic> check() const;
  // Throws std::invalid_argument listing every defect if check() finds any.
  void validate() const;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& description() const { return description_; }
  [[nodiscard]] const std::vector<Mode>& modes() const { return modes_; }
  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  [[nodiscard]] const std::vector<std::vector<int>>& out_edges() const { return out_; }
  [[nodiscard]] int initial_mode() const { return initial_; }
  [[nodiscard]] const std::optional<Guard>& init_set() const { return init_; }
  [[nodiscard]] int find_mode(const std::string& name) const;  // -1 if absent
  [[nodiscard]] const std::shared_ptr<SignalSpace>& space() const { return space_; }

 private:
  [[nodiscard]] int index_of(const std::string& mode, const char* role) const;
  void check_local(std::vector<Diagnostic>& out) const;
  void collect_writes(std::vector<SignalRef>& out) const;
  void collect_reads(std::vector<std::pair<SignalRef, std::string>>& out) const;

  std::string name_;
  std::string description_;
  std::shared_ptr<SignalSpace> space_;
  std::vector<Mode> modes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> out_;  // edge indices per mode, in priority order
  int initial_ = -1;
  std::optional<Guard> init_;
};

}  // namespace bimanip::skill
