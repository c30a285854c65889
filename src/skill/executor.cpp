#include "bimanip/skill/executor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace bimanip::skill {

struct Executor::Node {
  const Automaton* a = nullptr;
  std::string path;
  int mode = -1;
  double entered_at = 0.0;
  Status status = Status::Idle;
  bool fresh = true;  // the next flow call is the first in this mode
  bool halt_requested = false;
  bool halting = false;
  bool in_halt_path = false;
  int pending_edge = -1;  // edge waiting for the regions to finish halting
  std::vector<std::unique_ptr<Node>> regions;
  std::vector<Status> region_status;
  std::shared_ptr<const FailureCause> cause;

  [[nodiscard]] const Mode& current() const { return a->modes()[mode]; }
  [[nodiscard]] bool regions_done() const {
    return std::all_of(regions.begin(), regions.end(),
                       [](const auto& r) { return is_terminal(r->status); });
  }
  void refresh_regions() {
    region_status.resize(regions.size());
    for (std::size_t i = 0; i < regions.size(); ++i) region_status[i] = regions[i]->status;
  }
};

namespace {
std::shared_ptr<const SignalSpace> validated_space(const std::shared_ptr<const Automaton>& root) {
  if (!root) throw std::invalid_argument("executor: no automaton");
  root->validate();
  return root->space();
}
}  // namespace

Executor::Executor(std::shared_ptr<const Automaton> root, Environment* env, ExecutorOptions options)
    : root_automaton_(std::move(root)),
      env_(env),
      options_(options),
      state_(validated_space(root_automaton_)),
      macro_dt_(env ? env->servo_period_s() * options.servo_steps_per_macro
                    : options.macro_step_s) {
  if (options_.servo_steps_per_macro < 1)
    throw std::invalid_argument("executor: servo_steps_per_macro must be >= 1");
  if (!(macro_dt_ > 0.0)) throw std::invalid_argument("executor: the macro-step must be positive");
  if (options_.max_transitions_per_step < 1)
    throw std::invalid_argument("executor: max_transitions_per_step must be >= 1");
  root_ = std::make_unique<Node>();
  root_->a = root_automaton_.get();
  root_->path = root_automaton_->name();
}

Executor::~Executor() = default;

void Executor::emit(TraceEvent::Kind kind, const Node& node, std::string mode, std::string to,
                    const Edge* edge, NamedValues values, std::string message) {
  if (!options_.trace) return;
  TraceEvent e;
  e.kind = kind;
  e.t = state_.time_s;
  e.path = node.path;
  e.mode = std::move(mode);
  e.to = std::move(to);
  if (edge) {
    e.edge = edge->name;
    e.guard = edge->guard.text();
  }
  e.values = std::move(values);
  e.message = std::move(message);
  options_.trace->record(e);
}

NamedValues Executor::values_of(const Guard& guard, const Node& node) const {
  NamedValues out;
  for (SignalRef s : guard.reads()) out.emplace_back(s.name(), state_.format(s));
  if (guard.reads_timer()) {
    out.emplace_back("time_in_mode", fmt::format("{:.4g} s", state_.time_s - node.entered_at));
  }
  if (guard.reads_regions()) {
    for (const auto& r : node.regions) out.emplace_back(r->path, std::string(to_string(r->status)));
  }
  return out;
}

std::shared_ptr<const FailureCause> Executor::failed_region_cause(const Node& node) const {
  for (const auto& r : node.regions) {
    if (r->status == Status::Failed) return r->cause;
  }
  return nullptr;
}

void Executor::finish(Node& node, Status status, const std::string& message) {
  node.status = status;
  emit(TraceEvent::Kind::Outcome, node, node.mode >= 0 ? node.current().name : "",
       std::string(to_string(status)), nullptr, {}, message);
}

void Executor::fail(Node& node, const std::shared_ptr<FailureCause>& cause) {
  cause->t = state_.time_s;
  cause->path = node.path;
  if (cause->mode.empty() && node.mode >= 0) cause->mode = node.current().name;
  node.cause = cause;
  finish(node, Status::Failed, cause->to_string());
}

void Executor::enter(Node& node, int mode) {
  node.mode = mode;
  node.entered_at = state_.time_s;
  node.fresh = true;
  node.regions.clear();
  const Mode& m = node.current();
  emit(TraceEvent::Kind::Enter, node, m.name);
  switch (m.kind) {
    case ModeKind::Normal:
      break;
    case ModeKind::Success:
      finish(node, node.halting ? Status::Halted : Status::Succeeded, "");
      return;
    case ModeKind::Halted:
      finish(node, Status::Halted, "");
      return;
    case ModeKind::Failure:
      return;  // the caller fills the cause and finishes
  }
  for (const auto& child : m.regions) {
    auto r = std::make_unique<Node>();
    r->a = child.get();
    r->path = fmt::format("{}/{}/{}", node.path, m.name, child->name());
    start_node(*r);
    node.regions.push_back(std::move(r));
  }
  node.refresh_regions();
}

void Executor::start_node(Node& node) {
  node.status = Status::Running;
  const Automaton& a = *node.a;
  if (a.init_set()) {
    const GuardContext ctx{state_, 0.0, {}};
    if (!(*a.init_set())(ctx)) {
      node.mode = a.initial_mode();
      auto cause = std::make_shared<FailureCause>();
      cause->kind = "init";
      cause->what = a.init_set()->name();
      cause->text = a.init_set()->text();
      cause->values = values_of(*a.init_set(), node);
      fail(node, cause);
      return;
    }
  }
  enter(node, a.initial_mode());
}

void Executor::take(Node& node, int edge_index, int& fired) {
  const Edge& e = node.a->edges()[edge_index];
  NamedValues values = values_of(e.guard, node);
  emit(TraceEvent::Kind::Exit, node, node.current().name);
  emit(TraceEvent::Kind::Edge, node, node.a->modes()[e.from].name, node.a->modes()[e.to].name, &e,
       values);
  if (e.reset) e.reset->apply(state_);
  ++fired;
  // Read the failed region's cause before entering the target clears the regions.
  auto inner = e.guard.reads_regions() ? failed_region_cause(node) : nullptr;
  enter(node, e.to);
  if (node.current().kind == ModeKind::Failure) {
    auto cause = std::make_shared<FailureCause>();
    cause->mode = node.a->modes()[e.from].name;
    cause->kind = "edge";
    cause->what = e.name;
    cause->text = e.guard.text();
    cause->values = std::move(values);
    cause->inner = std::move(inner);
    fail(node, cause);
  }
}

void Executor::begin_halt(Node& node) {
  node.halting = true;
  node.status = Status::Halting;
  emit(TraceEvent::Kind::Halt, node, node.current().name, {}, nullptr, {}, "preemption requested");
  for (auto& r : node.regions) r->halt_requested = true;
}

void Executor::discrete(Node& node) {
  if (is_terminal(node.status)) return;
  if (node.halt_requested && !node.halting) begin_halt(node);
  for (auto& r : node.regions) discrete(*r);
  node.refresh_regions();

  int fired = 0;
  if (node.pending_edge >= 0 || (node.halting && !node.in_halt_path)) {
    if (!node.regions_done()) return;  // leaving takes time: wait for the regions to halt
    if (node.pending_edge >= 0) {
      const int e = node.pending_edge;
      node.pending_edge = -1;
      take(node, e, fired);
    } else {
      node.in_halt_path = true;
      const int halt_to = node.current().halt_to;
      if (halt_to < 0) {
        finish(node, Status::Halted, "no halting path");
        return;
      }
      emit(TraceEvent::Kind::Exit, node, node.current().name);
      enter(node, halt_to);
    }
    if (is_terminal(node.status)) return;
  }

  std::vector<std::string> chain;
  for (;;) {
    const GuardContext ctx{state_, state_.time_s - node.entered_at, node.region_status};
    const auto& outs = node.a->out_edges()[node.mode];
    const auto it = std::find_if(outs.begin(), outs.end(),
                                 [&](int e) { return node.a->edges()[e].guard(ctx); });
    if (it == outs.end()) break;
    const Edge& e = node.a->edges()[*it];
    chain.push_back(fmt::format("{}->{} ({})", node.a->modes()[e.from].name,
                                node.a->modes()[e.to].name, e.name));
    if (fired >= options_.max_transitions_per_step) {
      auto cause = std::make_shared<FailureCause>();
      cause->kind = "zeno";
      cause->what = e.name;
      cause->text = fmt::format("more than {} transitions in one macro-step: {}",
                                options_.max_transitions_per_step, fmt::join(chain, ", "));
      fail(node, cause);
      return;
    }
    if (!node.regions_done()) {
      // Leaving a mode halts its running regions first (releasing a grasp takes time).
      node.pending_edge = *it;
      for (auto& r : node.regions) r->halt_requested = true;
      emit(TraceEvent::Kind::Halt, node, node.current().name, {}, &e, values_of(e.guard, node),
           "edge waits for the regions to halt");
      return;
    }
    take(node, *it, fired);
    if (is_terminal(node.status)) return;
  }
  if (fired > 0) return;  // a newly entered mode's invariants are checked from the next step
  const Mode& m = node.current();
  const GuardContext ctx{state_, state_.time_s - node.entered_at, node.region_status};
  for (const Guard& inv : m.invariants) {
    if (inv(ctx)) continue;
    auto cause = std::make_shared<FailureCause>();
    cause->kind = "invariant";
    cause->what = inv.name();
    cause->text = inv.text();
    cause->values = values_of(inv, node);
    fail(node, cause);
    return;
  }
  if (auto inner = failed_region_cause(node); inner && !node.halting) {
    auto cause = std::make_shared<FailureCause>();
    cause->kind = "region";
    cause->what = "region failed";
    cause->text = "no edge handles the failure of a nested automaton";
    cause->inner = inner;
    fail(node, cause);
  }
}

void Executor::flows(Node& node) {
  if (is_terminal(node.status) || node.mode < 0) return;
  const Mode& m = node.current();
  if (m.flow) {
    FlowContext ctx{state_, state_.time_s, macro_dt_, state_.time_s - node.entered_at, node.fresh};
    m.flow->run(ctx);
  }
  node.fresh = false;
  for (auto& r : node.regions) flows(*r);
}

Status Executor::start() {
  if (root_->status != Status::Idle) return root_->status;
  if (env_) env_->sense(state_);
  start_node(*root_);
  return root_->status;
}

Status Executor::step() {
  if (root_->status == Status::Idle) start();
  if (is_terminal(root_->status)) return root_->status;
  if (env_) env_->sense(state_);
  discrete(*root_);
  if (is_terminal(root_->status)) return root_->status;
  flows(*root_);
  if (env_) {
    for (int i = 0; i < options_.servo_steps_per_macro; ++i) env_->servo_step();
  }
  ++steps_;
  state_.time_s = static_cast<double>(steps_) * macro_dt_;  // no drift from repeated sums
  return root_->status;
}

Status Executor::run(double max_duration_s) {
  const double until = state_.time_s + max_duration_s - 0.5 * macro_dt_;
  Status s = start();
  while (!is_terminal(s) && state_.time_s < until) s = step();
  return s;
}

void Executor::request_halt() { root_->halt_requested = true; }

Status Executor::status() const { return root_->status; }

const FailureCause* Executor::failure() const { return root_->cause.get(); }

std::vector<std::string> Executor::active_modes() const {
  std::vector<std::string> out;
  std::vector<const Node*> todo{root_.get()};
  while (!todo.empty()) {
    const Node* n = todo.front();
    todo.erase(todo.begin());
    if (n->mode >= 0) out.push_back(n->path + ":" + n->current().name);
    for (const auto& r : n->regions) todo.push_back(r.get());
  }
  return out;
}

}  // namespace bimanip::skill
