// Engine semantics: invariants, halting, static checks, traces and exports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/export.hpp"

using namespace bimanip::skill;

namespace {
bool has(const std::vector<Diagnostic>& found, Diagnostic::Kind kind,
         const std::string& mode = {}) {
  for (const auto& d : found) {
    if (d.kind == kind && (mode.empty() || d.mode == mode)) return true;
  }
  return false;
}

// A gripper-like skill: hold until told, the halting path opens and takes 0.1 s.
struct Holder {
  std::shared_ptr<SignalSpace> space = std::make_shared<SignalSpace>();
  Signal<double> force = space->declare<double>("force", "N", SignalOrigin::Parameter);
  Signal<double> width = space->declare<double>("width", "m", SignalOrigin::Internal);
  std::shared_ptr<Automaton> build() {
    auto h = std::make_shared<Automaton>("holder", space);
    auto w = width;
    h->mode("hold")
        .mode("open")
        .terminal("done", ModeKind::Success)
        .terminal("failed", ModeKind::Failure)
        .terminal("halted", ModeKind::Halted);
    h->flow("hold", {"keep width 0", {width}, [w](FlowContext& c) { c.x.set(w, 0.0); }});
    h->flow("open", {"open at 0.5 m/s", {width}, [w](FlowContext& c) {
                       c.x.set(w, c.x.get(w) + 0.5 * c.dt);
                     }});
    h->invariant("hold", Guard::below("force_ok", force, 50.0));
    h->edge("hold", "done", Guard::after("held_long_enough", 1.0));
    h->edge("open", "halted", Guard::above("opened", width, 0.049));
    h->edge("open", "failed", Guard::after("open_timeout", 1.0));
    h->halt_path("hold", "open");
    h->initial("hold");
    return h;
  }
};
}  // namespace

TEST(Engine, InvariantViolatedWithNoEdgeIsAFailureWithACause) {
  Holder holder;
  Executor ex(holder.build(), nullptr, {});
  EXPECT_EQ(ex.run(0.2), Status::Running);
  ex.state().set(holder.force, 80.0);
  EXPECT_EQ(ex.step(), Status::Failed);
  const FailureCause* cause = ex.failure();
  ASSERT_NE(cause, nullptr);
  EXPECT_EQ(cause->kind, "invariant");
  EXPECT_EQ(cause->what, "force_ok");
  EXPECT_EQ(cause->mode, "hold");
  EXPECT_NE(cause->to_string().find("force=80 N"), std::string::npos) << cause->to_string();
}

TEST(Engine, HaltingTakesItsOwnMultiStepPathAndIsNotAFailure) {
  Holder holder;
  MemoryTrace trace;
  ExecutorOptions opt;
  opt.trace = &trace;
  Executor ex(holder.build(), nullptr, opt);
  ex.run(0.2);
  ex.request_halt();
  EXPECT_EQ(ex.step(), Status::Halting);
  int steps = 1;
  while (ex.step() == Status::Halting) ++steps;
  EXPECT_EQ(ex.status(), Status::Halted);
  EXPECT_EQ(ex.failure(), nullptr);
  EXPECT_GE(steps, 4);  // 0.05 m at 0.5 m/s = 0.1 s = 5 macro-steps of 20 ms
  EXPECT_NEAR(ex.state().get(holder.width), 0.05, 0.011);
  EXPECT_EQ(trace.fired_edges().back(), "holder:open->halted");
}

TEST(Engine, RunsToSuccessAndTracesJsonLines) {
  Holder holder;
  std::ostringstream out;
  JsonLinesTrace json(out);
  Executor ex(holder.build(), nullptr, {1, 0.02, 16, &json});
  EXPECT_EQ(ex.run(2.0), Status::Succeeded);
  EXPECT_NEAR(ex.time_s(), 1.0, 1e-9);
  std::istringstream lines(out.str());
  std::string line;
  std::vector<nlohmann::json> events;
  while (std::getline(lines, line)) events.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(events.size(), 5u);  // enter hold, exit hold, edge, enter done, outcome
  EXPECT_EQ(events[2]["event"], "edge");
  EXPECT_EQ(events[2]["from"], "hold");
  EXPECT_EQ(events[2]["to"], "done");
  EXPECT_EQ(events[2]["edge"], "held_long_enough");
  EXPECT_EQ(events[2]["values"]["time_in_mode"], "1 s");
  EXPECT_EQ(events[4]["status"], "succeeded");
}

TEST(Engine, RejectsBadOptions) {
  Holder holder;
  EXPECT_THROW(Executor(holder.build(), nullptr, {1, 0.0, 16, nullptr}), std::invalid_argument);
  EXPECT_THROW(Executor(nullptr, nullptr, {}), std::invalid_argument);
}

TEST(StaticChecks, CatchEachDefectKind) {
  auto space = std::make_shared<SignalSpace>();
  const auto sensed = space->declare<double>("sensed", "N", SignalOrigin::Sensor);
  const auto orphan = space->declare<double>("orphan", "", SignalOrigin::Internal);
  Automaton a("bad", space);
  a.mode("start")
      .mode("stuck")
      .mode("loop_a")
      .mode("loop_b")
      .mode("island")
      .mode("no_fail")
      .terminal("ok", ModeKind::Success);
  EXPECT_TRUE(has(a.check(), Diagnostic::Kind::NoInitialMode));
  a.initial("start");
  a.edge("start", "stuck", Guard::above("to_stuck", sensed, 1));
  a.edge("start", "loop_a", Guard::above("reads_orphan", orphan, 1));
  a.edge("start", "no_fail", Guard::above("to_no_fail", sensed, 2));
  a.edge("no_fail", "ok", Guard::above("fine", sensed, 3));
  a.edge("loop_a", "loop_b", Guard::above("ab", sensed, 1));
  a.edge("loop_b", "loop_a", Guard::above("ba", sensed, 1));
  a.edge("island", "ok", Guard::above("never", sensed, 1));
  const auto found = a.check();
  EXPECT_TRUE(has(found, Diagnostic::Kind::NoWayOut, "stuck"));   // no outgoing edge
  EXPECT_TRUE(has(found, Diagnostic::Kind::NoWayOut, "loop_a"));  // cannot finish
  EXPECT_TRUE(has(found, Diagnostic::Kind::UnreachableMode, "island"));
  EXPECT_TRUE(has(found, Diagnostic::Kind::MissingFailureExit));  // no failure mode at all
  EXPECT_TRUE(has(found, Diagnostic::Kind::UnwrittenSignal));
  EXPECT_THROW(a.validate(), std::invalid_argument);
  a.terminal("failed", ModeKind::Failure);
  a.edge("start", "failed", Guard::after("timeout", 1));
  EXPECT_TRUE(has(a.check(), Diagnostic::Kind::MissingFailureExit, "no_fail"));
  EXPECT_FALSE(has(a.check(), Diagnostic::Kind::MissingFailureExit, "start"));
  try {
    a.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reads 'orphan', which no flow or reset writes"),
              std::string::npos);
  }
}

TEST(StaticChecks, BuildErrorsNameTheMode) {
  auto space = std::make_shared<SignalSpace>();
  Automaton a("x", space);
  a.mode("m");
  EXPECT_THROW(a.mode("m"), std::invalid_argument);
  try {
    a.edge("m", "nowhere", Guard::always("go"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nowhere'"), std::string::npos);
  }
  EXPECT_THROW(space->declare<bool>("v", "", SignalOrigin::Sensor);
               space->declare<double>("v", "", SignalOrigin::Sensor), std::invalid_argument);
  EXPECT_THROW((void)space->find<double>("missing"), std::invalid_argument);
}

TEST(Export, DotMermaidJsonAndSummaryShowEveryModeAndEdge) {
  Holder holder;
  const auto a = holder.build();
  const std::string dot = to_dot(*a);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u);
  EXPECT_NE(dot.find("hold -> done [label=\"held_long_enough"), std::string::npos);
  EXPECT_NE(dot.find("style=dashed"), std::string::npos);  // halting path
  const std::string mermaid = to_mermaid(*a);
  EXPECT_EQ(mermaid.rfind("stateDiagram-v2", 0), 0u);
  EXPECT_NE(mermaid.find("open --> halted : opened"), std::string::npos);
  const auto j = to_json(*a);
  EXPECT_EQ(j["modes"].size(), 5u);
  EXPECT_EQ(j["edges"].size(), 3u);
  EXPECT_EQ(j["modes"][0]["invariants"][0]["reads"][0], "force");
  const std::string text = describe(*a);
  EXPECT_NE(text.find("invariant force_ok: force < 50 N"), std::string::npos);
}

TEST(Signals, PosesRoundTripAndFormat) {
  auto space = std::make_shared<SignalSpace>();
  const auto pose = space->declare<Eigen::Isometry3d>("T_world_cube", "", SignalOrigin::Internal);
  const auto flag = space->declare<bool>("flag", "", SignalOrigin::Internal);
  State x(space);
  EXPECT_TRUE(x.get(pose).isApprox(Eigen::Isometry3d::Identity()));
  Eigen::Isometry3d T =
      Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  x.set(pose, T);
  x.set(flag, true);
  EXPECT_TRUE(x.get(pose).isApprox(T, 1e-12));
  EXPECT_EQ(x.format(flag), "true");
}
