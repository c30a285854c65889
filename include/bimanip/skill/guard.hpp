#pragma once
// Guards G (and invariants Dom, and the initial set Init): named, typed predicates over X that
// can be printed. Like Drake's witness functions they are declared with the signals they read,
// so a fired edge can report the values that made it fire, and the task builder can check that
// every signal a guard reads is written by someone.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "bimanip/skill/signal.hpp"

namespace bimanip::skill {

// Life cycle of a running automaton (BehaviorTree.CPP style: halting is not failing).
enum class Status : std::uint8_t { Idle, Running, Halting, Succeeded, Failed, Halted };
std::string_view to_string(Status status);
inline bool is_terminal(Status s) {
  return s == Status::Succeeded || s == Status::Failed || s == Status::Halted;
}

// What a guard may look at: X, the time spent in the current mode and, for a mode that runs
// nested automata (regions), their statuses.
struct GuardContext {
  const State& x;
  double time_in_mode_s = 0.0;
  std::span<const Status> regions{};
};

class Guard {
 public:
  using Predicate = std::function<bool(const GuardContext&)>;

  Guard(std::string name, std::string text, std::vector<SignalRef> reads, Predicate predicate,
        bool reads_regions = false);

  bool operator()(const GuardContext& ctx) const { return predicate_(ctx); }

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& text() const { return text_; }  // "arm1/wrist/fz > 5 N"
  [[nodiscard]] const std::vector<SignalRef>& reads() const { return reads_; }
  [[nodiscard]] bool reads_regions() const { return reads_regions_; }
  [[nodiscard]] bool reads_timer() const { return reads_timer_; }
  [[nodiscard]] bool unconditional() const { return unconditional_; }  // made by always()
  // Same predicate under another name (combinations get a generated one).
  [[nodiscard]] Guard named(std::string name) const;

  // Builders for the common predicates.
  static Guard above(std::string name, Signal<double> s, double threshold);      // s > threshold
  static Guard below(std::string name, Signal<double> s, double threshold);      // s < threshold
  static Guard abs_above(std::string name, Signal<double> s, double threshold);  // |s| > threshold
  static Guard norm_above(std::string name, Signal<Eigen::Vector3d> s, double threshold);
  static Guard is_true(std::string name, Signal<bool> s);
  static Guard is_false(std::string name, Signal<bool> s);
  static Guard after(std::string name, double seconds);  // time in mode >= seconds
  static Guard always(std::string name);
  // Region statuses (only meaningful on a mode that runs nested automata).
  static Guard regions_all(std::string name, Status status);
  static Guard regions_any(std::string name, Status status);
  // Anything else: say what it reads and how it reads, in words.
  static Guard custom(std::string name, std::string text, std::vector<SignalRef> reads,
                      Predicate predicate);

  friend Guard operator&&(const Guard& a, const Guard& b);
  friend Guard operator||(const Guard& a, const Guard& b);
  friend Guard operator!(const Guard& a);

 private:
  std::string name_;
  std::string text_;
  std::vector<SignalRef> reads_;
  Predicate predicate_;
  bool reads_regions_ = false;
  bool reads_timer_ = false;
  bool unconditional_ = false;
};

}  // namespace bimanip::skill
