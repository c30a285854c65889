#pragma once
// The time budget of a search, checked cheaply: the clock is read once every 1024 nodes
// (a few tens of microseconds of search), so stopping costs nothing measurable and the budget
// is overrun by at most one such interval.

#include <chrono>

namespace bimanip::cube {

class SearchBudget {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SearchBudget(double time_limit_ms)
      : start_(Clock::now()),
        deadline_(start_ + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double, std::milli>(time_limit_ms))) {}

  // Counts one node; true once the budget is spent (and from then on).
  bool tick() {
    if ((++nodes_ & 1023) == 0 && !exhausted_) exhausted_ = Clock::now() >= deadline_;
    return exhausted_;
  }
  [[nodiscard]] bool exhausted() const { return exhausted_; }
  [[nodiscard]] long long nodes() const { return nodes_; }
  [[nodiscard]] double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  Clock::time_point start_;
  Clock::time_point deadline_;
  long long nodes_ = 0;
  bool exhausted_ = false;
};

}  // namespace bimanip::cube
