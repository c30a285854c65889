#pragma once
// Where a long `bimanip run` is (stage, turns done of planned, sim time, sim seconds per wall
// second): on a terminal a status line rewritten in place under the run's own lines, 4 times a
// second; elsewhere (a log, a pipe, a campaign's run.log) a plain `progress:` line every 15 s of
// wall time, so that logs stay short and the run's other lines stay as they are.

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

#include "app/status_line.hpp"

namespace bimanip::agents {
class EventLog;
class PlanExecution;
}  // namespace bimanip::agents

namespace bimanip::app {

class RunProgress {
 public:
  using Interval = std::chrono::steady_clock::duration;
  RunProgress(std::ostream& out, bool terminal,
              Interval terminal_every = std::chrono::milliseconds(250),
              Interval log_every = std::chrono::seconds(15));

  // One of the run's own lines, printed above the status line.
  void print(const std::string& line) { line_.print(line); }
  // At every servo step (cheap: the clock is read every 64th call): the stage from the MP's last
  // `stage` event in `log`, the turns from `execution` (null before the plan).
  void sample(double sim_s, const agents::EventLog& log, const agents::PlanExecution* execution);
  // The stage and sim time, for the video's caption ("123.4 s  turn 5/19 R").
  [[nodiscard]] std::string caption(double sim_s) const;
  // Removes the status line (before the run's closing lines).
  void clear() { line_.clear(); }

 private:
  void follow(const agents::EventLog& log);

  std::ostream& out_;
  StatusLine line_;
  Interval every_;
  long long calls_ = 0;
  std::size_t lines_seen_ = 0;
  std::string stage_ = "start";
  std::chrono::steady_clock::time_point wall0_, next_;
  double sim0_ = -1.0;
};

}  // namespace bimanip::app
