// Engine overhead per macro-step, apart from the physics: the library's Turn skill held in its
// `rotate` mode (four guarded edges and an invariant evaluated each step, the flow run) with an
// environment that does nothing; the same nested two levels deep in a two-arm task; and, for
// scale, one macro-step of the test plant with the control programs (10 servo steps of 2 ms).
#include <benchmark/benchmark.h>

#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

using namespace bimanip;
using effector::Arm;

namespace {
class FrozenEnvironment final : public skill::Environment {
 public:
  void sense(skill::State&) override {}
  void servo_step() override {}
  // Time barely advances, so no timer guard or timeout ever fires: a steady state in one mode.
  [[nodiscard]] double servo_period_s() const override { return 1e-12; }
};

struct Fixture {
  robot::CellModel cell = robot::load_cell_model(robot::default_cell_path());
  plant::PlantCell plant{cell};
  skill::library::CellIo io{plant, cell};
};

void hold_in_rotate(benchmark::State& state, bool nested) {
  Fixture f;
  FrozenEnvironment env;
  std::shared_ptr<const skill::Automaton> task =
      skill::library::find_skill("turn").build(f.io, Arm::A2, {});
  if (nested) task = skill::parallel_phases("task", {{nullptr, task}});
  skill::Executor ex(task, &env, {});
  ex.state().set(f.io.signals(Arm::A2).both_contacts, true);
  ex.step();
  ex.step();
  for (auto _ : state) benchmark::DoNotOptimize(ex.step());
  if (ex.status() != skill::Status::Running) state.SkipWithError("the skill left its mode");
  state.counters["modes"] = static_cast<double>(ex.active_modes().size());
}

void BM_TurnRotateMacroStep(benchmark::State& state) { hold_in_rotate(state, false); }
void BM_TurnNestedInTwoArmTaskMacroStep(benchmark::State& state) { hold_in_rotate(state, true); }

void BM_PlantAndControlMacroStep(benchmark::State& state) {
  Fixture f;
  f.io.initialize();
  for (auto _ : state) {
    for (int i = 0; i < 10; ++i) f.io.servo_step();
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(0.02 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
}  // namespace

BENCHMARK(BM_TurnRotateMacroStep);
BENCHMARK(BM_TurnNestedInTwoArmTaskMacroStep);
BENCHMARK(BM_PlantAndControlMacroStep);
BENCHMARK_MAIN();
