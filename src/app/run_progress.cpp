#include "app/run_progress.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>

#include "bimanip/agents/event_log.hpp"
#include "bimanip/agents/plan_execution.hpp"

namespace bimanip::app {

RunProgress::RunProgress(std::ostream& out, bool terminal, Interval terminal_every,
                         Interval log_every)
    : out_(out), line_(out, terminal), every_(terminal ? terminal_every : log_every) {}

void RunProgress::sample(double sim_s, const agents::EventLog& log,
                         const agents::PlanExecution* execution) {
  if (log.lines().size() != lines_seen_) follow(log);
  if (calls_++ % 64 != 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (sim0_ < 0) {
    sim0_ = sim_s;
    wall0_ = now;
    next_ = now + every_;
    return;
  }
  if (now < next_) return;
  next_ = now + every_;
  const double wall_s = std::chrono::duration<double>(now - wall0_).count();
  std::string status = fmt::format("sim {:.1f} s | {}", sim_s, stage_);
  if (execution != nullptr)
    status +=
        fmt::format(" | {}/{} turns done", execution->turns().size(), execution->turns_planned());
  status += fmt::format(" | {:.1f} sim s per wall s", wall_s > 0 ? (sim_s - sim0_) / wall_s : 0.0);
  if (line_.terminal())
    line_.show(status);
  else
    out_ << "progress:  " << status << '\n' << std::flush;
}

std::string RunProgress::caption(double sim_s) const {
  return fmt::format("{:.1f} s  {}", sim_s, stage_);
}

// The MP's `stage` events name what the run does now: "localize", "turn 5/19 R", ...
void RunProgress::follow(const agents::EventLog& log) {
  const auto& lines = log.lines();
  for (; lines_seen_ < lines.size(); ++lines_seen_) {
    const std::string& l = lines[lines_seen_];
    if (l.find(R"("event":"stage")") == std::string::npos) continue;
    const auto j = nlohmann::json::parse(l, nullptr, false);
    if (j.is_object() && j.contains("stage") && j["stage"].is_string())
      stage_ = j["stage"].get<std::string>();
  }
}

}  // namespace bimanip::app
