#pragma once
// The time budget of a search, checked cheaply: the clock is read once every 1024 nodes
// (a few tens of microseconds of search), so stopping costs nothing measurable and the budget
// is overrun by at most one such interval. The budget is wall-clock time (steady clock) or,
// for measurements on a shared machine, the CPU time of the searching thread; and, when given,
// a count of nodes, which makes the search's result the same on any machine.

#include <chrono>

#include "bimanip/common/clock.hpp"
#include "bimanip/cube/two_phase_solver.hpp"  // BudgetClock

namespace bimanip::cube {

class SearchBudget {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SearchBudget(double time_limit_ms, BudgetClock clock = BudgetClock::Wall,
                        long long max_nodes = 0)
      : clock_(clock),
        start_(Clock::now()),
        budget_start_(now_ms()),
        deadline_ms_(budget_start_ + time_limit_ms),
        max_nodes_(max_nodes) {}

  // Counts one node; true once the budget is spent (and from then on).
  bool tick() {
    ++nodes_;
    if (exhausted_) return true;
    if (max_nodes_ > 0 && nodes_ >= max_nodes_) exhausted_ = true;
    if ((nodes_ & 1023) == 0 && !exhausted_) exhausted_ = now_ms() >= deadline_ms_;
    return exhausted_;
  }
  [[nodiscard]] bool exhausted() const { return exhausted_; }
  [[nodiscard]] long long nodes() const { return nodes_; }
  // Time used so far on the budget's own clock.
  [[nodiscard]] double used_ms() const { return now_ms() - budget_start_; }
  // Wall-clock time since the start, whatever clock the budget runs on.
  [[nodiscard]] double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  [[nodiscard]] double now_ms() const {
    return clock_ == BudgetClock::Wall ? common::wall_ms() : common::thread_cpu_ms();
  }

  BudgetClock clock_;
  Clock::time_point start_;
  double budget_start_;
  double deadline_ms_;
  long long max_nodes_;  // 0: no count
  long long nodes_ = 0;
  bool exhausted_ = false;
};

}  // namespace bimanip::cube
