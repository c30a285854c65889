#include "bimanip/skill/automaton.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <queue>
#include <stdexcept>

namespace bimanip::skill {

std::string_view to_string(ModeKind kind) {
  switch (kind) {
    case ModeKind::Normal:
      return "normal";
    case ModeKind::Success:
      return "success";
    case ModeKind::Failure:
      return "failure";
    case ModeKind::Halted:
      return "halted";
  }
  return "?";
}

std::string_view to_string(Diagnostic::Kind kind) {
  switch (kind) {
    case Diagnostic::Kind::NoInitialMode:
      return "no-initial-mode";
    case Diagnostic::Kind::UnreachableMode:
      return "unreachable-mode";
    case Diagnostic::Kind::NoWayOut:
      return "no-way-out";
    case Diagnostic::Kind::MissingFailureExit:
      return "missing-failure-exit";
    case Diagnostic::Kind::UnwrittenSignal:
      return "unwritten-signal";
  }
  return "?";
}

Automaton::Automaton(std::string name, std::shared_ptr<SignalSpace> space, std::string description)
    : name_(std::move(name)), description_(std::move(description)), space_(std::move(space)) {
  if (!space_) throw std::invalid_argument(fmt::format("automaton '{}': no signal space", name_));
}

int Automaton::find_mode(const std::string& name) const {
  for (std::size_t i = 0; i < modes_.size(); ++i) {
    if (modes_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Automaton::index_of(const std::string& mode, const char* role) const {
  const int i = find_mode(mode);
  if (i < 0)
    throw std::invalid_argument(
        fmt::format("automaton '{}': {} names unknown mode '{}'", name_, role, mode));
  return i;
}

Automaton& Automaton::mode(const std::string& name, const std::string& description) {
  if (name.empty())
    throw std::invalid_argument(fmt::format("automaton '{}': empty mode name", name_));
  if (find_mode(name) >= 0) {
    throw std::invalid_argument(
        fmt::format("automaton '{}': mode '{}' declared twice", name_, name));
  }
  Mode m;
  m.name = name;
  m.description = description;
  modes_.push_back(std::move(m));
  out_.emplace_back();
  return *this;
}

Automaton& Automaton::terminal(const std::string& name, ModeKind kind,
                               const std::string& description) {
  if (kind == ModeKind::Normal) {
    throw std::invalid_argument(fmt::format(
        "automaton '{}': terminal mode '{}' needs kind success, failure or halted", name_, name));
  }
  mode(name, description);
  modes_.back().kind = kind;
  return *this;
}

Automaton& Automaton::flow(const std::string& mode, Flow f) {
  Mode& m = modes_[index_of(mode, "flow")];
  if (m.kind != ModeKind::Normal) {
    throw std::invalid_argument(
        fmt::format("automaton '{}': terminal mode '{}' cannot have a flow", name_, mode));
  }
  if (!f.run)
    throw std::invalid_argument(
        fmt::format("automaton '{}': flow of mode '{}' is empty", name_, mode));
  m.flow = std::move(f);
  return *this;
}

Automaton& Automaton::invariant(const std::string& mode, Guard guard) {
  modes_[index_of(mode, "invariant")].invariants.push_back(std::move(guard));
  return *this;
}

Automaton& Automaton::region(const std::string& mode, std::shared_ptr<const Automaton> child) {
  if (!child)
    throw std::invalid_argument(
        fmt::format("automaton '{}': null region in mode '{}'", name_, mode));
  if (child->space() != space_) {
    throw std::invalid_argument(
        fmt::format("automaton '{}': region '{}' of mode '{}' uses another signal space", name_,
                    child->name(), mode));
  }
  modes_[index_of(mode, "region")].regions.push_back(std::move(child));
  return *this;
}

Automaton& Automaton::halt_path(const std::string& mode, const std::string& first_halt_mode) {
  const int target = index_of(first_halt_mode, "halt path");
  modes_[index_of(mode, "halt path")].halt_to = target;
  return *this;
}

Automaton& Automaton::edge(const std::string& from, const std::string& to, Guard guard,
                           std::optional<Reset> reset) {
  const int f = index_of(from, "edge source");
  const int t = index_of(to, "edge target");
  if (modes_[f].kind != ModeKind::Normal) {
    throw std::invalid_argument(
        fmt::format("automaton '{}': edge from terminal mode '{}'", name_, from));
  }
  out_[f].push_back(static_cast<int>(edges_.size()));
  std::string name = guard.name();
  edges_.push_back(Edge{f, t, std::move(name), std::move(guard), std::move(reset)});
  return *this;
}

Automaton& Automaton::initial(const std::string& mode, std::optional<Guard> init) {
  initial_ = index_of(mode, "initial");
  init_ = std::move(init);
  return *this;
}

void Automaton::collect_writes(std::vector<SignalRef>& out) const {
  for (const Mode& m : modes_) {
    if (m.flow) out.insert(out.end(), m.flow->writes.begin(), m.flow->writes.end());
    for (const auto& child : m.regions) child->collect_writes(out);
  }
  for (const Edge& e : edges_) {
    if (e.reset) out.insert(out.end(), e.reset->writes.begin(), e.reset->writes.end());
  }
}

void Automaton::collect_reads(std::vector<std::pair<SignalRef, std::string>>& out) const {
  for (const Edge& e : edges_) {
    for (SignalRef s : e.guard.reads()) {
      out.emplace_back(s, fmt::format("{}: guard '{}' of edge {} -> {}", name_, e.guard.name(),
                                      modes_[e.from].name, modes_[e.to].name));
    }
  }
  for (const Mode& m : modes_) {
    for (const Guard& g : m.invariants) {
      for (SignalRef s : g.reads()) {
        out.emplace_back(s, fmt::format("{}: invariant '{}' of mode {}", name_, g.name(), m.name));
      }
    }
    for (const auto& child : m.regions) child->collect_reads(out);
  }
  if (init_) {
    for (SignalRef s : init_->reads()) out.emplace_back(s, fmt::format("{}: initial set", name_));
  }
}

void Automaton::check_local(std::vector<Diagnostic>& out) const {
  using K = Diagnostic::Kind;
  if (initial_ < 0) {
    out.push_back({K::NoInitialMode, name_, "", "no initial mode declared"});
    return;
  }
  const std::size_t n = modes_.size();
  // Forward reachability over edges and halting paths.
  std::vector<bool> reached(n, false);
  std::queue<int> todo;
  reached[initial_] = true;
  todo.push(initial_);
  while (!todo.empty()) {
    const int q = todo.front();
    todo.pop();
    std::vector<int> next;
    for (int e : out_[q]) next.push_back(edges_[e].to);
    if (modes_[q].halt_to >= 0) next.push_back(modes_[q].halt_to);
    for (int t : next) {
      if (!reached[t]) {
        reached[t] = true;
        todo.push(t);
      }
    }
  }
  // Backward reachability from terminal modes: a mode that cannot reach one never finishes.
  std::vector<bool> finishes(n, false);
  for (std::size_t q = 0; q < n; ++q) finishes[q] = modes_[q].kind != ModeKind::Normal;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : edges_) {
      if (finishes[e.to] && !finishes[e.from]) finishes[e.from] = changed = true;
    }
  }
  const bool has_failure_mode = std::any_of(
      modes_.begin(), modes_.end(), [](const Mode& m) { return m.kind == ModeKind::Failure; });
  if (!has_failure_mode) {
    out.push_back(
        {K::MissingFailureExit, name_, "", "no failure mode: the automaton cannot say it failed"});
  }
  for (std::size_t q = 0; q < n; ++q) {
    const Mode& m = modes_[q];
    if (!reached[q]) {
      out.push_back({K::UnreachableMode, name_, m.name,
                     fmt::format("mode '{}' cannot be reached from the initial mode '{}'", m.name,
                                 modes_[initial_].name)});
    }
    if (m.kind != ModeKind::Normal) continue;
    if (out_[q].empty()) {
      out.push_back(
          {K::NoWayOut, name_, m.name, fmt::format("mode '{}' has no outgoing edge", m.name)});
    } else if (!finishes[q]) {
      out.push_back({K::NoWayOut, name_, m.name,
                     fmt::format("no terminal mode can be reached from mode '{}'", m.name)});
    }
    const bool failure_edge = std::any_of(out_[q].begin(), out_[q].end(), [&](int e) {
      return modes_[edges_[e].to].kind == ModeKind::Failure;
    });
    // A mode left unconditionally or after a fixed time (a pass-through, a wait) cannot get
    // stuck; any other needs a failure exit.
    const bool pass_through = std::any_of(out_[q].begin(), out_[q].end(), [&](int e) {
      const Guard& g = edges_[e].guard;
      return g.unconditional() || (g.reads_timer() && g.reads().empty() && !g.reads_regions());
    });
    if (has_failure_mode && !failure_edge && !pass_through && m.invariants.empty() &&
        m.regions.empty()) {
      out.push_back({K::MissingFailureExit, name_, m.name,
                     fmt::format("mode '{}' has neither an edge to a failure mode nor an invariant",
                                 m.name)});
    }
  }
  for (const Mode& m : modes_) {
    for (const auto& child : m.regions) child->check_local(out);
  }
}

std::vector<Diagnostic> Automaton::check() const {
  std::vector<Diagnostic> out;
  check_local(out);
  std::vector<SignalRef> writes;
  collect_writes(writes);
  std::vector<std::pair<SignalRef, std::string>> reads;
  collect_reads(reads);
  std::vector<SignalRef> reported;
  for (const auto& [signal, where] : reads) {
    if (signal.info->origin != SignalOrigin::Internal) continue;
    if (std::find(writes.begin(), writes.end(), signal) != writes.end()) continue;
    if (std::find(reported.begin(), reported.end(), signal) != reported.end()) continue;
    reported.push_back(signal);
    out.push_back(
        {Diagnostic::Kind::UnwrittenSignal, name_, "",
         fmt::format("{} reads '{}', which no flow or reset writes", where, signal.name())});
  }
  return out;
}

void Automaton::validate() const {
  const std::vector<Diagnostic> found = check();
  if (found.empty()) return;
  std::string message = fmt::format("automaton '{}' has {} defect(s):", name_, found.size());
  for (const Diagnostic& d : found) {
    message += fmt::format("\n  [{}] {}: {}", to_string(d.kind), d.automaton, d.message);
  }
  throw std::invalid_argument(message);
}

}  // namespace bimanip::skill
