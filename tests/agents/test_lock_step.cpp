// The processes in lock-step on the test plant: same seed, same event log; the barrier between
// phases; a failed skill halts the other arm and ends the run with its cause.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bimanip/agents/lock_step.hpp"
#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::agents {
namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

effector::JointVector pose(double q1, double q3) {
  effector::JointVector q = effector::JointVector::Zero();
  q[0] = q1;
  q[2] = q3;
  return q;
}

struct Rig {
  plant::PlantCell plant;
  skill::library::CellIo io;
  explicit Rig(unsigned seed) : plant(model(), config(seed)), io(plant, model()) {
    io.initialize();
  }
  static plant::PlantConfig config(unsigned seed) {
    plant::PlantConfig c;
    c.seed = seed;
    c.ft_noise_force_n = 0.5;  // seeded noise: the run must still be reproducible
    return c;
  }
  static ArmSkill move(Arm arm, const effector::JointVector& q, double timeout_s = 20.0) {
    SkillCommand c{0, "move", "test move", {}, 60.0};
    c.parameters.set("path", skill::ConfigPath{q}).set("timeout_s", timeout_s);
    return {arm, c};
  }
};

std::vector<nlohmann::json> parse(const std::vector<std::string>& lines) {
  std::vector<nlohmann::json> out;
  for (const auto& l : lines) out.push_back(nlohmann::json::parse(l));
  return out;
}

// Phase 1: arm1 moves a little, arm2 a lot; phase 2: arm1 moves back.
std::vector<Phase> two_phases(Rig& rig) {
  return {Phase{"test",
                "both move",
                {rig.move(Arm::A1, pose(0.1, 0.0)), rig.move(Arm::A2, pose(-0.8, 0.5))},
                {}},
          Phase{"test", "arm1 back", {rig.move(Arm::A1, pose(0.0, 0.0))}, {}}};
}

TEST(LockStep, SameSeedGivesTheSameEventLog) {
  std::vector<std::string> logs[2];
  for (auto& log : logs) {
    Rig rig(7);
    PhaseList task(two_phases(rig));
    LockStep run(rig.io, task);
    ASSERT_TRUE(run.run().success);
    log = run.log().lines();
  }
  EXPECT_GT(logs[0].size(), 10u);
  EXPECT_EQ(logs[0], logs[1]);
}

TEST(LockStep, NextPhaseWaitsForBothArms) {
  Rig rig(1);
  PhaseList task(two_phases(rig));
  LockStep run(rig.io, task);
  const MpResult& r = run.run();
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.phases_done, 2);
  double arm1_end = -1, arm2_end = -1, second_start = -1;
  int starts = 0;
  for (const auto& e : parse(run.log().lines())) {
    if (e["event"] == "skill_end" && e["process"] == "ecp1" && arm1_end < 0) arm1_end = e["t"];
    if (e["event"] == "skill_end" && e["process"] == "ecp2") arm2_end = e["t"];
    if (e["event"] == "skill_start" && ++starts == 3) second_start = e["t"];
  }
  ASSERT_GT(arm1_end, 0);
  ASSERT_GT(arm2_end, arm1_end) << "arm2's motion is the longer one";
  EXPECT_GE(second_start, arm2_end) << "phase 2 began before arm2 reached the barrier";
  // The arms really are where the phases sent them.
  EXPECT_NEAR(rig.plant.read(Arm::A2).joints.position[0], -0.8, 0.01);
  EXPECT_NEAR(rig.plant.read(Arm::A1).joints.position[0], 0.0, 0.01);
}

TEST(LockStep, FailurePropagatesWithItsCause) {
  Rig rig(1);
  PhaseList task(
      {Phase{"test",
             "too fast",
             {rig.move(Arm::A1, pose(1.2, 0.5), 0.2), rig.move(Arm::A2, pose(-0.8, 0.5))},
             {}},
       Phase{"test", "never", {rig.move(Arm::A1, pose(0.0, 0.0))}, {}}});
  LockStep run(rig.io, task);
  const MpResult& r = run.run();
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.success);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->process, "ecp1");
  EXPECT_EQ(r.failure->phase, "too fast");
  EXPECT_EQ(r.failure->guard, "timeout");
  EXPECT_NE(r.failure->cause.find("arm1.move"), std::string::npos) << r.failure->cause;
  EXPECT_EQ(r.phases_done, 0);
  bool arm2_halted = false, phase2 = false;
  for (const auto& e : parse(run.log().lines())) {
    if (e["event"] == "skill_end" && e["process"] == "ecp2") arm2_halted = e["status"] == "halted";
    if (e["event"] == "phase" && e["phase"] == "never") phase2 = true;
  }
  EXPECT_TRUE(arm2_halted) << "the other arm's skill was not halted";
  EXPECT_FALSE(phase2);
  // Halted well before its motion would have ended.
  EXPECT_GT(std::abs(rig.plant.read(Arm::A2).joints.position[0] + 0.8), 0.1);
}

TEST(LockStep, TaskCheckFailureNamesTheStage) {
  struct Checking final : Task {
    std::optional<Phase> next(const PhaseOutcome* last) override {
      if (last == nullptr) return Phase{"sensing", "look", {}, {}};
      throw TaskFailure("sensing", "cube_seen", "no cube in the image");
    }
  } task;
  Rig rig(1);
  LockStep run(rig.io, task);
  const MpResult& r = run.run();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->stage, "sensing");
  EXPECT_EQ(r.failure->guard, "cube_seen");
  EXPECT_EQ(r.failure->process, "mp");
}

// A command is data: the ECP builds the named library skill; a name or a parameter it cannot
// build from is that skill's failure, named, not a crash.
TEST(LockStep, ASkillCommandTheLibraryCannotBuildFailsNamingWhy) {
  Rig rig(1);
  SkillCommand unknown{0, "fly", "to the moon", {}, 10.0};
  SkillCommand bad{0, "move", "short path", {}, 10.0};
  bad.parameters.set("path", skill::ConfigPath{Eigen::VectorXd::Zero(5)});  // 5 joints, not 6
  for (const auto& [command, what] :
       {std::pair{unknown, std::string("no skill named 'fly'")},
        std::pair{bad, std::string("'path' point 0 has 5 values, expected 6")}}) {
    PhaseList task({Phase{"test", "build", {{Arm::A1, command}}, {}}});
    LockStep run(rig.io, task);
    const MpResult& r = run.run();
    ASSERT_TRUE(r.failure.has_value());
    EXPECT_EQ(r.failure->guard, "parameters");
    EXPECT_EQ(r.failure->process, "ecp1");
    EXPECT_NE(r.failure->cause.find(what), std::string::npos) << r.failure->cause;
    EXPECT_NE(r.failure->skill.find(command.label), std::string::npos) << r.failure->skill;
  }
}

TEST(LockStep, SimTimeBudgetEndsTheRun) {
  Rig rig(1);
  const double t0 = rig.plant.time_s();  // after CellIo::initialize's settling
  PhaseList task({Phase{"test", "long", {rig.move(Arm::A2, pose(-1.2, 0.5))}, {}}});
  LockStep run(rig.io, task, {10, 0.1});
  const MpResult& r = run.run();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->guard, "budget");
  EXPECT_LE(rig.plant.time_s() - t0, 0.15);
}

// An error nothing expected, thrown from inside the loop, ends the run named (guard "exception",
// its message as the cause) instead of escaping it, so the run's outputs are still written.
TEST(LockStep, AnUnexpectedErrorEndsTheRunNamed) {
  struct Throwing final : Task {
    std::optional<Phase> next(const PhaseOutcome* last) override {
      if (last == nullptr) return Phase{"sensing", "look", {}, {}};
      throw std::runtime_error("the simulator is unstable");
    }
  } task;
  Rig rig(1);
  LockStep run(rig.io, task);
  const MpResult& r = run.run();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->guard, "exception");
  EXPECT_EQ(r.failure->stage, "sensing");
  EXPECT_EQ(r.failure->cause, "the simulator is unstable");
}

}  // namespace
}  // namespace bimanip::agents
