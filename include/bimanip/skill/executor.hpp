#pragma once
// Runs an automaton (and everything nested in it) at a fixed macro-step over the servo step.
// Each macro-step: the environment senses into X; discrete transitions are taken (inner regions
// first, edges in declaration order, instantaneous chains allowed up to a bound: more is Zeno);
// the invariants of the resulting modes are checked; the flows run; the environment advances
// N servo steps. Deterministic: no threads, no wall clock.

#include <memory>
#include <string>
#include <vector>

#include "bimanip/skill/automaton.hpp"
#include "bimanip/skill/trace.hpp"

namespace bimanip::skill {

// What the automata act on: sensors in, servo-rate control programs and plant out.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual void sense(State& x) = 0;  // once per macro-step, before the guards
  virtual void servo_step() = 0;     // one servo period of the control programs and the plant
  [[nodiscard]] virtual double servo_period_s() const = 0;
};

struct ExecutorOptions {
  int servo_steps_per_macro = 10;  // 10 x 2 ms = 20 ms macro-step
  double macro_step_s = 0.02;      // used only when there is no environment
  int max_transitions_per_step = 16;
  TraceSink* trace = nullptr;
};

class Executor {
 public:
  // Validates `root` (throws listing the defects) and prepares X for its signal space.
  Executor(std::shared_ptr<const Automaton> root, Environment* env, ExecutorOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  State& state() { return state_; }
  [[nodiscard]] const State& state() const { return state_; }

  Status start();                     // enters the initial mode (checks Init); idempotent
  Status step();                      // one macro-step; starts first if needed
  Status run(double max_duration_s);  // steps until terminal or the duration has passed
  void request_halt();                // preemption: the active modes take their halting paths

  [[nodiscard]] Status status() const;
  [[nodiscard]] const FailureCause* failure() const;
  [[nodiscard]] double time_s() const { return state_.time_s; }
  [[nodiscard]] double macro_step_s() const { return macro_dt_; }
  [[nodiscard]] std::vector<std::string> active_modes() const;  // "path:mode", outermost first

 private:
  struct Node;
  void start_node(Node& node);
  void enter(Node& node, int mode);
  void take(Node& node, int edge, int& fired);
  void finish(Node& node, Status status, const std::string& message);
  void fail(Node& node, const std::shared_ptr<FailureCause>& cause);
  void discrete(Node& node);
  void begin_halt(Node& node);
  void flows(Node& node);
  [[nodiscard]] NamedValues values_of(const Guard& guard, const Node& node) const;
  [[nodiscard]] std::shared_ptr<const FailureCause> failed_region_cause(const Node& node) const;
  void emit(TraceEvent::Kind kind, const Node& node, std::string mode, std::string to = {},
            const Edge* edge = nullptr, NamedValues values = {}, std::string message = {});

  std::shared_ptr<const Automaton> root_automaton_;
  Environment* env_;
  ExecutorOptions options_;
  State state_;
  double macro_dt_;
  long long steps_ = 0;
  std::unique_ptr<Node> root_;
};

}  // namespace bimanip::skill
