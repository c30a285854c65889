// Composition: sequence, two-arm phases with barriers, retry and fallback.
#include <gtest/gtest.h>

#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/executor.hpp"

using namespace bimanip::skill;

namespace {
// A phase that takes `duration` seconds, or fails at `fail_at` (when >= 0).
std::shared_ptr<Automaton> timed(const std::shared_ptr<SignalSpace>& space, const std::string& name,
                                 double duration, double fail_at = -1, double halt_time = 0.0) {
  auto a = std::make_shared<Automaton>(name, space);
  a->mode("work").terminal("done", ModeKind::Success).terminal("failed", ModeKind::Failure);
  a->edge("work", "done", Guard::after("finished", duration));
  a->edge("work", "failed", Guard::after("broke", fail_at >= 0 ? fail_at : 1e9));
  if (halt_time > 0) {
    a->mode("let_go").terminal("halted", ModeKind::Halted);
    a->edge("let_go", "halted", Guard::after("let_go_done", halt_time));
    a->edge("let_go", "failed", Guard::after("let_go_timeout", 10 * halt_time));
    a->halt_path("work", "let_go");
  }
  a->initial("work");
  return a;
}

double entry_time(const MemoryTrace& t, const std::string& path, const std::string& mode) {
  for (const auto& e : t.events()) {
    if (e.kind == TraceEvent::Kind::Enter && e.path == path && e.mode == mode) return e.t;
  }
  return -1;
}
}  // namespace

TEST(Compose, SequenceRunsStepsInOrder) {
  auto space = std::make_shared<SignalSpace>();
  MemoryTrace trace;
  Executor ex(sequence("seq", {timed(space, "a", 0.1), timed(space, "b", 0.2)}), nullptr,
              {1, 0.02, 16, &trace});
  EXPECT_EQ(ex.run(1.0), Status::Succeeded);
  EXPECT_NEAR(ex.time_s(), 0.3, 1e-9);
  EXPECT_NEAR(entry_time(trace, "seq", "2_b"), 0.1, 1e-9);
}

TEST(Compose, BarrierMakesTheFasterArmWait) {
  auto space = std::make_shared<SignalSpace>();
  MemoryTrace trace;
  auto task =
      parallel_phases("task", {{timed(space, "arm1_grasp", 0.1), timed(space, "arm2_grasp", 0.3)},
                               {timed(space, "arm1_turn", 0.2), nullptr}});
  Executor ex(task, nullptr, {1, 0.02, 16, &trace});
  EXPECT_EQ(ex.run(2.0), Status::Succeeded);
  // arm1 finished its grasp at 0.1 s but starts turning only when arm2 is done at 0.3 s.
  EXPECT_NEAR(entry_time(trace, "task/phase2/arm1_turn", "work"), 0.3, 1e-9);
  EXPECT_NEAR(ex.time_s(), 0.5, 1e-9);
}

TEST(Compose, FailureOfOneArmHaltsTheOtherThenFailsWithTheCause) {
  auto space = std::make_shared<SignalSpace>();
  MemoryTrace trace;
  auto task = parallel_phases(
      "task", {{timed(space, "arm1", 1.0, -1, 0.1), timed(space, "arm2", 1.0, 0.2)}});
  Executor ex(task, nullptr, {1, 0.02, 16, &trace});
  EXPECT_EQ(ex.run(2.0), Status::Failed);
  // arm2 fails at 0.2 s; arm1's halting path takes 0.1 s more before the task fails.
  EXPECT_NEAR(ex.time_s(), 0.3, 0.021);
  ASSERT_NE(ex.failure(), nullptr);
  EXPECT_EQ(ex.failure()->root_cause().what, "broke");
  EXPECT_EQ(ex.failure()->root_cause().path, "task/phase1/arm2");
  EXPECT_GE(entry_time(trace, "task/phase1/arm1", "let_go"), 0.2);
}

TEST(Compose, RetryRecoversAndGivesUpAfterMaxAttempts) {
  auto space = std::make_shared<SignalSpace>();
  const auto tries = space->declare<double>("tries", "", SignalOrigin::Internal);
  // Fails on the first two tries, succeeds on the third.
  auto flaky = std::make_shared<Automaton>("flaky", space);
  flaky->mode("count")
      .mode("work")
      .terminal("done", ModeKind::Success)
      .terminal("failed", ModeKind::Failure);
  flaky->edge("count", "work", Guard::always("go"),
              Reset{"tries += 1", {tries}, [tries](State& x) { x.set(tries, x.get(tries) + 1); }});
  flaky->edge("work", "failed", Guard::below("unlucky", tries, 2.5));
  flaky->edge("work", "done", Guard::after("worked", 0.04));
  flaky->initial("count");
  auto wiggle = timed(space, "wiggle", 0.06);
  {
    MemoryTrace trace;
    Executor ex(retry("turn", flaky, wiggle, 3), nullptr, {1, 0.02, 16, &trace});
    EXPECT_EQ(ex.run(2.0), Status::Succeeded);
    EXPECT_EQ(ex.state().get(tries), 3.0);
    EXPECT_EQ(ex.state().get(space->find<double>("turn/attempts")), 3.0);
  }
  {
    Executor ex(retry("turn", flaky, wiggle, 2), nullptr, {});
    EXPECT_EQ(ex.run(2.0), Status::Failed);
    EXPECT_EQ(ex.failure()->what, "attempts_exhausted");
    EXPECT_EQ(ex.failure()->root_cause().what, "unlucky");
  }
}

TEST(Compose, FallbackRunsTheAlternative) {
  auto space = std::make_shared<SignalSpace>();
  Executor ex(fallback("fb", timed(space, "first", 1.0, 0.1), timed(space, "second", 0.1)), nullptr,
              {});
  EXPECT_EQ(ex.run(2.0), Status::Succeeded);
  EXPECT_NEAR(ex.time_s(), 0.2, 1e-9);
}

TEST(Compose, NestedTaskPassesStaticChecksAndRejectsForeignSpaces) {
  auto space = std::make_shared<SignalSpace>();
  auto other = std::make_shared<SignalSpace>();
  EXPECT_NO_THROW(
      sequence("s", {retry("r", timed(space, "a", 0.1), nullptr, 2), timed(space, "b", 0.1)})
          ->validate());
  EXPECT_THROW(sequence("s", {timed(space, "a", 0.1), timed(other, "b", 0.1)}),
               std::invalid_argument);
}
