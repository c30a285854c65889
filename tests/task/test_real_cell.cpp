// The planner on the real cell (config/cell.yaml, config/task.yaml, robot/'s kinematics).

#include <gtest/gtest.h>

#include "bimanip/cube/move.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/fixed_rule_planner.hpp"
#include "bimanip/task/manipulation_planner.hpp"
#include "bimanip/task/plan_benchmark.hpp"
#include "bimanip/task/plan_output.hpp"
#include "bimanip/task/plan_verifier.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "planner_fixture.hpp"

namespace bimanip::task {
namespace {

const PlannerSetup& setup() {
  static const auto s = PlannerSetup::load();
  return *s;
}

// The cube the turns solve: the solved cube scrambled by their inverse.
cube::CubieCube scrambled_for(const std::vector<cube::FaceTurn>& turns) {
  cube::CubieCube c;
  for (const auto& t : cube::inverse(turns)) cube::apply(c, t);
  return c;
}

Verification replay(const ManipulationPlan& plan) {
  const auto steps = to_skills(setup().cell(), plan);
  return verify_plan(setup().oracle(), setup().cell().layout().geometry,
                     plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
}

TEST(RealCell, EveryGraspOfOptimalAndFixedPlansPassesTheIndependentReplay) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto moves = test::random_turns(8, seed);
    for (const ManipulationPlan& plan :
         {plan_optimal(setup().cell(), moves), plan_fixed(setup().cell(), moves)}) {
      ASSERT_TRUE(plan.feasible) << plan.strategy << ": " << plan.reason;
      const Verification v = replay(plan);
      EXPECT_TRUE(v.ok) << plan.strategy << " seed " << seed << ": " << v.error;
      EXPECT_GE(v.grasps_checked, 2 + 2 * static_cast<int>(moves.size() - 1) / 2);
      EXPECT_EQ(v.turns_made, moves);
      EXPECT_TRUE(v.final_cube.is_solved());
    }
  }
}

TEST(RealCell, ReplayCatchesAGraspThatIsNotWhereItClaims) {
  const auto plan = plan_optimal(setup().cell(), test::random_turns(3, 4));
  ASSERT_TRUE(plan.feasible);
  auto steps = to_skills(setup().cell(), plan);
  for (auto& s : steps)
    if (s.skill == SkillKind::Grasp) {
      s.roll = (s.roll + 1) % 4;  // claims another roll than the joints reach
      break;
    }
  const Verification v =
      verify_plan(setup().oracle(), setup().cell().layout().geometry,
                  plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("grasp"), std::string::npos) << v.error;
}

TEST(RealCell, WristStaysInsideItsRangeEvenForRepeatedTurnsOneWay) {
  // R R R R ... would wind joint 6 past its range if one arm always turned the same way.
  std::vector<cube::FaceTurn> moves;
  for (int i = 0; i < 6; ++i) moves.push_back({i % 2 ? cube::Face::L : cube::Face::R, 1});
  const ManipulationPlan plan = plan_optimal(setup().cell(), moves);
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const auto& kin = setup().kinematics();
  for (const auto& s : to_skills(setup().cell(), plan)) {
    EXPECT_TRUE(kin.arm(s.arm).within_limits(s.q_target));
    EXPECT_LE(std::abs(s.q_target[5]), 167.9 * M_PI / 180.0);
  }
  EXPECT_TRUE(replay(plan).ok) << replay(plan).error;
}

TEST(RealCell, FixedRuleIsFeasibleAndNeverCheaperThanTheOptimum) {
  for (std::uint32_t seed = 10; seed < 15; ++seed) {
    const auto moves = test::random_turns(10, seed);
    const auto optimal = plan_optimal(setup().cell(), moves);
    const auto fixed = plan_fixed(setup().cell(), moves);
    ASSERT_TRUE(optimal.feasible && fixed.feasible) << optimal.reason << fixed.reason;
    EXPECT_LE(optimal.estimated_time_s, fixed.estimated_time_s + 1e-9) << "seed " << seed;
    EXPECT_EQ(fixed.regrasps(setup().cell()).slide, 0);  // the rule never slides
  }
}

TEST(RealCell, JsonHasTheSchemaMembers) {
  const auto plan = plan_optimal(setup().cell(), test::random_turns(4, 2));
  const auto j = plan_to_json(setup().cell(), plan, to_skills(setup().cell(), plan));
  for (const char* key :
       {"moves", "estimated_time_s", "gripper_closures", "regrasps", "feasible", "steps"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* kind : {"full", "slide", "transfer", "handover"})
    EXPECT_TRUE(j["regrasps"].contains(kind));
  EXPECT_EQ(j["moves"], cube::format_moves(plan.moves));
  ASSERT_FALSE(j["steps"].empty());
  for (const auto& s : j["steps"]) {
    EXPECT_TRUE(s.contains("skill") && s.contains("arm") && s.contains("q_target"));
    if (s["skill"] == "Grasp") {
      EXPECT_TRUE(s["grasp"].contains("type") && s["grasp"].contains("approach_world"));
    }
    if (s["skill"] == "Turn") {
      EXPECT_TRUE(s["turn"].contains("axis_world") && s["turn"].contains("angle_rad"));
    }
  }
}

TEST(RealCell, BadPlannerConfigNamesTheKey) {
  const auto message = [](const std::string& yaml) {
    try {
      (void)parse_planner_config(yaml, "test.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("planner: {times: {slide_s: -1}}").find("planner.times.slide_s"),
            std::string::npos);
  EXPECT_NE(message("planner: {times: {gripper_speed: 1}}").find("gripper_speed: unknown key"),
            std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0]]}").find("cube_positions[0]"),
            std::string::npos);
  EXPECT_NE(message("planner: {start_orientation: 30}").find("start_orientation"),
            std::string::npos);
}

TEST(RealCell, CellTheJawsCannotHoldIsRejected) {
  auto model = robot::load_cell_model(robot::default_cell_path());
  model.cube_size_m = 0.09;  // its diagonal is wider than the jaws open
  try {
    PlannerSetup s(model, PlannerConfig{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("infeasible cell"), std::string::npos) << e.what();
  }
}

TEST(RealCell, ArmsTooFarApartGiveAnInfeasiblePlanWithTheReason) {
  auto model = robot::load_cell_model(robot::default_cell_path());
  model.T_world_base[0].translation().x() = -3.0;
  PlannerSetup far(model, PlannerConfig{});
  const auto plan = plan_optimal(far.cell(), test::random_turns(2, 1));
  EXPECT_FALSE(plan.feasible);
  EXPECT_NE(plan.reason.find("arm1"), std::string::npos) << plan.reason;
}

}  // namespace
}  // namespace bimanip::task
