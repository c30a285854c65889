// `bench run`'s figures from runs' summaries: per seed and over the solved runs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "app/run_bench.hpp"

namespace bimanip::app {
namespace {

// A summary and plan as `bimanip run` writes them, with the members the bench reads.
RunBenchInput run(std::uint64_t seed, double robot_s, double estimate_s, double reach_s) {
  RunBenchInput r;
  r.seed = seed;
  r.outcome = "solved";
  r.summary = nlohmann::json{
      {"robot_time_s", robot_s},
      {"plan_estimated_s", estimate_s - 3.3},
      {"robot_time_estimated_s", estimate_s},
      {"identify_time_s", 3.3},
      {"turns", {{{"planned_rad", M_PI / 2}}, {{"planned_rad", -M_PI}}}},
      {"time_by_skill",
       {{"skills",
         {{"reach", {{"count", 2}, {"arm_s", reach_s}}}, {"turn", {{"count", 2}, {"arm_s", 5.0}}}}},
        {"both_arms_s", 1.5},
        {"phases_s", robot_s}}}};
  r.plan =
      nlohmann::json{{"turns", 2},
                     {"gripper_closures", 4},
                     {"regrasps", {{"transfer", 3}, {"full", 1}, {"slide", 2}, {"handover", 0}}}};
  return r;
}

TEST(RunBench, EachSeedHasItsTimesPlanSizeAndSkills) {
  const nlohmann::json b = run_bench_json({run(7, 200.0, 150.0, 40.0)}, "optimal");
  const nlohmann::json& s = b.at("seeds").at(0);
  EXPECT_EQ(s.at("seed"), 7);
  EXPECT_DOUBLE_EQ(s.at("estimate_ratio").get<double>(), 0.75);
  EXPECT_EQ(s.at("quarter_turns"), 3);  // a quarter and a half turn
  EXPECT_EQ(s.at("moves"), 2);
  EXPECT_EQ(s.at("transfers"), 3);
  EXPECT_EQ(s.at("regrasps"), 3);
  EXPECT_DOUBLE_EQ(s.at("time_by_skill_s").at("reach").get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(s.at("both_arms_s").get<double>(), 1.5);
}

TEST(RunBench, AggregatesCountOnlySolvedRuns) {
  RunBenchInput failed = run(3, 999.0, 10.0, 999.0);
  failed.outcome = "failed";
  const nlohmann::json b =
      run_bench_json({run(1, 100.0, 90.0, 10.0), failed, run(2, 300.0, 150.0, 30.0)}, "fixed");
  EXPECT_EQ(b.at("runs"), 3);
  EXPECT_EQ(b.at("solved"), 2);
  EXPECT_DOUBLE_EQ(b.at("robot_time_s").at("mean").get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(b.at("robot_time_s").at("max").get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(b.at("robot_time_estimated_s").at("mean").get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(b.at("estimate_ratio").at("min").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(b.at("estimate_ratio").at("max").get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(b.at("time_by_skill_s").at("reach").at("mean").get<double>(), 20.0);
  const std::string table = run_bench_table(b);
  EXPECT_NE(table.find("2 of 3 runs solved"), std::string::npos) << table;
  EXPECT_NE(table.find("(failed)"), std::string::npos) << table;
}

TEST(RunBench, ARunWithoutSummaryIsListedWithoutFigures) {
  RunBenchInput crashed;
  crashed.seed = 5;
  crashed.outcome = "crashed";
  const nlohmann::json b = run_bench_json({crashed}, "optimal");
  EXPECT_EQ(b.at("solved"), 0);
  EXPECT_TRUE(b.at("robot_time_s").is_null());
  EXPECT_FALSE(b.at("seeds").at(0).contains("robot_time_s"));
  EXPECT_NE(run_bench_table(b).find("crashed"), std::string::npos);
}

TEST(RunBench, ASummaryWithoutItsFiguresIsNamed) {
  RunBenchInput r = run(9, 100.0, 90.0, 10.0);
  r.summary->erase("time_by_skill");
  try {
    (void)run_bench_json({r}, "optimal");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seed 9: summary.json has no 'time_by_skill'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bimanip::app
