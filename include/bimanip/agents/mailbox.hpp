#pragma once
// A FIFO queue between two processes. Lock-step mode runs every process on one thread in a fixed
// order, so a plain deque is enough and delivery order is deterministic.

#include <deque>
#include <optional>
#include <utility>

namespace bimanip::agents {

template <class T>
class Mailbox {
 public:
  void post(T message) { queue_.push_back(std::move(message)); }
  std::optional<T> take() {
    if (queue_.empty()) return std::nullopt;
    T m = std::move(queue_.front());
    queue_.pop_front();
    return m;
  }
  [[nodiscard]] bool empty() const { return queue_.empty(); }
  [[nodiscard]] std::size_t size() const { return queue_.size(); }

 private:
  std::deque<T> queue_;
};

}  // namespace bimanip::agents
