// Hybrid semantics on classic automata whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "bimanip/skill/executor.hpp"

using namespace bimanip::skill;

namespace {

// Thermostat: heater on, x' = a (T_on - x); off, x' = -a x. Switches off at 22, on at 18.
struct Thermostat {
  static constexpr double a = 0.5, T_on = 30.0, kLow = 18.0, kHigh = 22.0;
  std::shared_ptr<SignalSpace> space = std::make_shared<SignalSpace>();
  Signal<double> x = space->declare<double>("temperature", "degC", SignalOrigin::Internal);
  std::shared_ptr<Automaton> automaton = build();

  std::shared_ptr<Automaton> build() {
    auto h = std::make_shared<Automaton>("thermostat", space);
    auto sx = x;
    h->mode("on").mode("off").terminal("broken", ModeKind::Failure);
    // The flows integrate exactly over the macro-step (linear ODEs), so only event detection
    // (at step granularity) separates the run from the closed form.
    h->flow("on", {"x' = a (T_on - x)", {x}, [sx](FlowContext& c) {
                     c.x.set(sx, T_on + (c.x.get(sx) - T_on) * std::exp(-a * c.dt));
                   }});
    h->flow("off", {"x' = -a x", {x}, [sx](FlowContext& c) {
                      c.x.set(sx, c.x.get(sx) * std::exp(-a * c.dt));
                    }});
    h->edge("on", "off",
            Guard::custom("hot", "temperature >= 22", {x},
                          [sx](const GuardContext& c) { return c.x.get(sx) >= kHigh; }));
    h->edge("off", "on",
            Guard::custom("cold", "temperature <= 18", {x},
                          [sx](const GuardContext& c) { return c.x.get(sx) <= kLow; }));
    h->invariant("on", Guard::below("below_30", x, 29.9));
    h->invariant("off", Guard::above("above_0", x, 0.0));
    h->edge("on", "broken", Guard::above("overheat", x, 29.0));
    h->initial("on", Guard::below("starts_cold", x, kHigh));
    return h;
  }
};

std::vector<double> edge_times(const MemoryTrace& trace) {
  std::vector<double> out;
  for (const auto& e : trace.events()) {
    if (e.kind == TraceEvent::Kind::Edge) out.push_back(e.t);
  }
  return out;
}

}  // namespace

TEST(Thermostat, SwitchingTimesMatchTheClosedForm) {
  Thermostat th;
  MemoryTrace trace;
  ExecutorOptions opt;
  opt.macro_step_s = 1e-3;
  opt.trace = &trace;
  Executor ex(th.automaton, nullptr, opt);
  ex.state().set(th.x, Thermostat::kLow);
  ex.run(20.0);
  EXPECT_EQ(ex.status(), Status::Running);
  const double heat =
      std::log((Thermostat::T_on - Thermostat::kLow) / (Thermostat::T_on - Thermostat::kHigh)) /
      Thermostat::a;
  const double cool = std::log(Thermostat::kHigh / Thermostat::kLow) / Thermostat::a;
  const auto times = edge_times(trace);
  ASSERT_GE(times.size(), 4u);
  // Each switch is detected at most one macro-step late; errors add up over switches.
  double expected = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    expected += (k % 2 == 0) ? heat : cool;
    EXPECT_NEAR(times[k], expected, (k + 1) * 1.5e-3) << "switch " << k;
  }
}

TEST(Thermostat, InitialSetIsChecked) {
  Thermostat th;
  Executor ex(th.automaton, nullptr, {});
  ex.state().set(th.x, 25.0);
  EXPECT_EQ(ex.start(), Status::Failed);
  ASSERT_NE(ex.failure(), nullptr);
  EXPECT_EQ(ex.failure()->kind, "init");
  EXPECT_NE(ex.failure()->to_string().find("temperature=25 degC"), std::string::npos);
}

namespace {
// Bouncing ball: x'' = -g; guard x <= 0 and v < 0; reset v := -e v, x := 0.
struct Ball {
  static constexpr double g = 9.81;
  std::shared_ptr<SignalSpace> space = std::make_shared<SignalSpace>();
  Signal<double> x = space->declare<double>("ball/height", "m", SignalOrigin::Internal);
  Signal<double> v = space->declare<double>("ball/velocity", "m/s", SignalOrigin::Internal);
  Signal<double> apex = space->declare<double>("ball/apex", "m", SignalOrigin::Internal);

  std::shared_ptr<Automaton> build(double e) {
    auto h = std::make_shared<Automaton>("ball", space);
    auto sx = x, sv = v, sa = apex;
    h->mode("fly").terminal("lost", ModeKind::Failure);
    h->flow("fly", {"x' = v, v' = -g", {x, v, apex}, [=](FlowContext& c) {
                      const double x0 = c.x.get(sx), v0 = c.x.get(sv);
                      c.x.set(sx, x0 + v0 * c.dt - 0.5 * g * c.dt * c.dt);
                      c.x.set(sv, v0 - g * c.dt);
                      c.x.set(sa, std::max(c.x.get(sa), c.x.get(sx)));
                    }});
    const Guard ground = Guard::custom(
        "ground", "height <= 0 and velocity <= 0", {x, v},
        [=](const GuardContext& c) { return c.x.get(sx) <= 0.0 && c.x.get(sv) <= 0.0; });
    h->edge("fly", "fly", ground,
            Reset{"v := -e v, x := 0, apex := 0", {x, v, apex}, [=](State& s) {
                    s.set(sv, -e * s.get(sv));
                    s.set(sx, 0.0);
                    s.set(sa, 0.0);
                  }});
    h->edge("fly", "lost", Guard::below("fell_through", x, -0.5));
    h->initial("fly");
    return h;
  }
};
}  // namespace

TEST(BouncingBall, BounceTimesAndHeightsMatchTheClosedForm) {
  Ball ball;
  const double e = 0.8, h0 = 1.0, dt = 1e-4;
  MemoryTrace trace;
  ExecutorOptions opt;
  opt.macro_step_s = dt;
  opt.trace = &trace;
  Executor ex(ball.build(e), nullptr, opt);
  ex.state().set(ball.x, h0);
  std::vector<double> apexes;
  double last_apex = 0.0;
  std::size_t seen = 0;
  while (ex.time_s() < 3.5) {
    ex.step();
    const auto times = edge_times(trace);
    if (times.size() > seen) {
      apexes.push_back(last_apex);
      seen = times.size();
    }
    last_apex = ex.state().get(ball.apex);
  }
  const auto times = edge_times(trace);
  ASSERT_GE(times.size(), 4u);
  // Closed form: t1 = sqrt(2 h0 / g); then flights of 2 e^k v1 / g; apex heights e^(2k) h0.
  const double t1 = std::sqrt(2 * h0 / Ball::g);
  const double v1 = Ball::g * t1;
  double expected = t1;
  for (std::size_t k = 0; k < 4; ++k) {
    // Detected up to one step late, and each late bounce lengthens the next flight by 2e x that.
    EXPECT_NEAR(times[k], expected, (k + 1) * 3 * dt) << "bounce " << k;
    expected += 2 * std::pow(e, k + 1) * v1 / Ball::g;
  }
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_NEAR(apexes[k], std::pow(e, 2 * k) * h0, 2e-3) << "apex after bounce " << k;
  }
  EXPECT_EQ(ex.status(), Status::Running);
}

TEST(Zeno, BallWithoutRestitutionIsDetectedAsZeno) {
  // e = 0: after the reset the guard (x <= 0, v <= 0) still holds, so the self-loop would fire
  // without end within one macro-step; the executor must report it, not spin.
  Ball ball;
  ExecutorOptions opt;
  opt.macro_step_s = 1e-3;
  Executor ex(ball.build(0.0), nullptr, opt);
  ex.state().set(ball.x, 0.1);
  EXPECT_EQ(ex.run(2.0), Status::Failed);
  ASSERT_NE(ex.failure(), nullptr);
  EXPECT_EQ(ex.failure()->kind, "zeno");
  EXPECT_NEAR(ex.failure()->t, std::sqrt(2 * 0.1 / Ball::g), 2e-3);
  EXPECT_NE(ex.failure()->text.find("fly->fly (ground)"), std::string::npos);
}

TEST(Zeno, PingPongBetweenTwoModesIsDetected) {
  auto space = std::make_shared<SignalSpace>();
  const auto level = space->declare<double>("level", "", SignalOrigin::Parameter);
  auto h = std::make_shared<Automaton>("pingpong", space);
  h->mode("a").mode("b").terminal("failed", ModeKind::Failure);
  h->edge("a", "b", Guard::above("high", level, 0.5));
  h->edge("b", "a", Guard::above("still_high", level, 0.5));
  h->edge("a", "failed", Guard::after("timeout", 10));
  h->edge("b", "failed", Guard::after("timeout", 10));
  h->initial("a");
  ExecutorOptions opt;
  opt.max_transitions_per_step = 8;
  Executor ex(h, nullptr, opt);
  EXPECT_EQ(ex.run(0.1), Status::Running);  // level 0: nothing fires
  ex.state().set(level, 1.0);
  EXPECT_EQ(ex.step(), Status::Failed);
  EXPECT_EQ(ex.failure()->kind, "zeno");
  EXPECT_NE(ex.failure()->text.find("more than 8 transitions"), std::string::npos);
}
