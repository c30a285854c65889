#include <gtest/gtest.h>

#include <limits>

#include "bimanip/task/co_optimizer.hpp"
#include "bimanip/task/manipulation_planner.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "bimanip/task/skill_plan.hpp"
#include "bimanip/task/time_split.hpp"
#include "exhaustive_plan_search.hpp"
#include "planner_fixture.hpp"

namespace bimanip::task {
namespace {

using test::Exhaustive;
using test::random_turns;
using test::ToyArmOracle;

TEST(ManipulationPlanner, MatchesExhaustiveSearchOnShortRandomSequences) {
  // A tight wrist (120 degrees) keeps the brute force small and makes the winding matter.
  const auto oracle = ToyArmOracle::facing(2.1, 120.0);
  const auto cell = test::toy_cell(oracle);
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    auto moves = random_turns(2, seed);
    for (auto& m : moves)
      m.quarter_turns = m.quarter_turns == 2 ? 1 : m.quarter_turns;  // no half turn fits
    const ManipulationPlan plan = plan_optimal(cell, moves);
    Exhaustive search(cell, moves);
    const double best = search.best();
    ASSERT_TRUE(plan.feasible) << plan.reason;
    EXPECT_GT(search.paths(), 1);
    EXPECT_NEAR(plan.estimated_time_s, best, 1e-9) << "seed " << seed;
  }
}

TEST(ManipulationPlanner, MatchesExhaustiveSearchWithSplitHalfTurns) {
  // With a 120-degree wrist no single wrist makes a half turn: only both wrists at once, a
  // quarter each the opposite way (a split turn), can. The brute force enumerates them too.
  const auto oracle = ToyArmOracle::facing(2.1, 120.0);
  const auto cell = test::toy_cell(oracle);
  int splits = 0;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    auto moves = random_turns(2, seed);
    moves[0].quarter_turns = 2;
    const ManipulationPlan plan = plan_optimal(cell, moves);
    ASSERT_TRUE(plan.feasible) << plan.reason;
    Exhaustive search(cell, moves);
    EXPECT_NEAR(plan.estimated_time_s, search.best(), 1e-9) << "seed " << seed;
    for (const auto& t : plan.turns) {
      if (t.move.quarter_turns != 2) continue;
      ASSERT_TRUE(t.option.split()) << "seed " << seed;
      EXPECT_EQ(t.option.signed_quarters, t.option.partner_quarters);
      EXPECT_NE(t.option.after.placement, t.before.placement);  // the cube turned a quarter too
      ++splits;
    }
  }
  EXPECT_EQ(splits, 3);
}

TEST(ManipulationPlanner, PlanTimeIsTheSumOfItsParts) {
  // On the real cell (the toy one is too permissive for a quick long plan).
  const auto setup = PlannerSetup::load();
  const PlanningCell& cell = setup->cell();
  const auto moves = random_turns(12, 7);
  const ManipulationPlan plan = plan_optimal(cell, moves);
  ASSERT_TRUE(plan.feasible) << plan.reason;
  ASSERT_EQ(plan.turns.size(), moves.size());
  ASSERT_EQ(plan.between.size(), moves.size() - 1);
  double sum = plan.initial.cost_s + plan.release.cost_s;
  for (const auto& t : plan.turns) sum += t.option.cost_s;
  for (const auto& t : plan.between) sum += t.cost_s;
  EXPECT_NEAR(plan.estimated_time_s, sum, 1e-9);
  // The skills' schedule ends at the plan's time, and no arm does two things at once.
  const auto steps = to_skills(cell, plan);
  double end = 0.0;
  PerArm<double> arm_free{0.0, 0.0};
  for (const auto& s : steps) {
    end = std::max(end, s.start_s + s.duration_s);
    EXPECT_GE(s.start_s + 1e-9, arm_free[s.arm]);
    arm_free[s.arm] = s.start_s + s.duration_s;
  }
  EXPECT_NEAR(end, plan.estimated_time_s, 1e-9);
  EXPECT_EQ(steps.front().start_s, 0.0);
  // Both arms reach for the first grasps at once when both grasp at the start placement; after
  // an initial pick the other arm reaches while the holder carries the cube.
  if (plan.initial.ops[1].kind == OpKind::Grasp) {
    EXPECT_EQ(steps[2].start_s, 0.0);
  } else {
    ASSERT_EQ(steps[2].skill, SkillKind::Transfer);
    ASSERT_NE(steps[3].arm, steps[2].arm);
    EXPECT_LT(steps[3].start_s, steps[2].start_s + steps[2].duration_s);
  }
  // The split of the time into gripper, arm, wrist and overhead parts loses nothing.
  const TimeSplit split = time_split(cell, plan);
  EXPECT_NEAR(split.total_s(), plan.estimated_time_s, 1e-9);
  EXPECT_NEAR(split.turn_overhead_s, cell.motion().times().turn_overhead_s * 12, 1e-9);
  EXPECT_GT(split.gripper_s, 0.0);
  EXPECT_GT(split.arm_motion_s, 0.0);
  EXPECT_GT(split.turn_motion_s, 0.0);
  // Consecutive parts connect: each transition starts where the turn before it ended and
  // ends where the next turn starts.
  for (std::size_t k = 0; k + 1 < plan.turns.size(); ++k) {
    const auto& t = plan.between[k];
    if (t.count == 0) {
      EXPECT_EQ(plan.turns[k].option.after, plan.turns[k + 1].before);
      continue;
    }
    const Operation& first = t.ops[0];
    const Operation& last = t.ops[static_cast<std::size_t>(t.count - 1)];
    const auto& after = plan.turns[k].option.after.state;
    const auto& before = plan.turns[k + 1].before.state;
    EXPECT_EQ(first.from_state, after[first.arm]);
    EXPECT_EQ(last.to_state, before[last.arm]);
  }
}

TEST(ManipulationPlanner, EmptySequenceIsAnEmptyFeasiblePlan) {
  const auto oracle = ToyArmOracle::facing();
  const auto cell = test::toy_cell(oracle);
  const ManipulationPlan plan = plan_optimal(cell, {});
  EXPECT_TRUE(plan.feasible);
  EXPECT_EQ(plan.estimated_time_s, 0.0);
}

TEST(ManipulationPlanner, UnreachableFaceIsInfeasibleWithAReason) {
  // Bases 4 m apart: the toy arms (1.4 m reach) cannot touch the cube.
  const auto oracle = ToyArmOracle::facing(4.0);
  const auto cell = test::toy_cell(oracle);
  const ManipulationPlan plan = plan_optimal(cell, random_turns(3, 1));
  EXPECT_FALSE(plan.feasible);
  EXPECT_NE(plan.reason.find("out of reach"), std::string::npos) << plan.reason;
}

TEST(ManipulationPlanner, CoOptimizationKeepsTheCandidateTheGivenTimeFavours) {
  // By the search's model the shortest sequence wins; a time that counts it slow (as the cell's
  // execution may) picks the other, and the saving is counted in that time.
  const auto oracle = ToyArmOracle::facing();
  const auto cell = test::toy_cell(oracle);
  const std::vector<std::vector<cube::FaceTurn>> candidates{random_turns(2, 1), random_turns(4, 2)};
  const CoOptimized by_model = choose_fastest(cell, candidates);
  ASSERT_EQ(by_model.best_index, 0);
  EXPECT_DOUBLE_EQ(by_model.best_time_s, by_model.best.estimated_time_s);
  const CoOptimized by_time = choose_fastest(cell, candidates, [](const ManipulationPlan& p) {
    return 100.0 - static_cast<double>(p.moves.size());
  });
  EXPECT_EQ(by_time.best_index, 1);
  EXPECT_EQ(by_time.best.moves.size(), 4U);
  EXPECT_DOUBLE_EQ(by_time.saving_s(), 2.0);
}

}  // namespace
}  // namespace bimanip::task
