// The run's progress: on a terminal one line rewritten in place under the run's own lines, in a
// log plain `progress:` lines; both name the stage from the event log and the rate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/run_progress.hpp"
#include "bimanip/agents/event_log.hpp"

namespace bimanip::app {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// Enough samples for the clock to be read twice past a zero interval.
void samples(RunProgress& p, const agents::EventLog& log, double t0) {
  for (int i = 0; i < 130; ++i) p.sample(t0 + 0.002 * i, log, nullptr);
}

TEST(RunProgress, OnATerminalOneLineIsRewrittenUnderTheRunsLines) {
  std::ostringstream out;
  agents::EventLog log;
  RunProgress p(out, true, std::chrono::nanoseconds(0), std::chrono::hours(1));
  log.record(0.0, "mp", "stage", {{"stage", "localize"}});
  samples(p, log, 0.0);
  EXPECT_THAT(out.str(), StartsWith("\r\033[Ksim "));
  EXPECT_THAT(out.str(), HasSubstr("| localize |"));
  EXPECT_THAT(out.str(), HasSubstr("sim s per wall s"));
  EXPECT_THAT(out.str(), Not(HasSubstr("\n")));  // nothing scrolls
  out.str("");
  p.print("[   3.320 s] localize   cube at ...");
  // The status line erased, the run's line printed, the status line drawn again under it.
  EXPECT_THAT(out.str(), StartsWith("\r\033[K[   3.320 s] localize   cube at ...\nsim "));
  log.record(5.0, "mp", "stage", {{"stage", "turn 1/2 R"}});
  samples(p, log, 5.0);
  EXPECT_EQ(p.caption(5.3), "5.3 s  turn 1/2 R");
  out.str("");
  p.clear();
  EXPECT_EQ(out.str(), "\r\033[K");
}

TEST(RunProgress, ElsewherePlainLinesAtTheLogsRate) {
  std::ostringstream out;
  agents::EventLog log;
  log.record(0.0, "mp", "stage", {{"stage", "identify"}});
  {
    RunProgress slow(out, false, std::chrono::nanoseconds(0), std::chrono::hours(1));
    samples(slow, log, 0.0);
    slow.print("a line");
  }
  EXPECT_EQ(out.str(), "a line\n");  // not an hour yet: no progress line
  out.str("");
  RunProgress p(out, false, std::chrono::hours(1), std::chrono::nanoseconds(0));
  samples(p, log, 0.0);
  EXPECT_THAT(out.str(), StartsWith("progress:  sim "));
  EXPECT_THAT(out.str(), HasSubstr("| identify |"));
  EXPECT_THAT(out.str(), Not(HasSubstr("\r")));
  EXPECT_THAT(out.str(), Not(HasSubstr("\033")));
}

}  // namespace
}  // namespace bimanip::app
