// `bimanip plan` end to end.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../app/cli_runner.hpp"

namespace {

using bimanip::test::run_cli;

TEST(PlanCli, MovesGiveATableWithTheSummary) {
  const auto r = run_cli("plan --moves \"R U F'\"");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* text : {"3 turns", "estimated robot time", "gripper closures", "re-grasps",
                           "planning time", "Turn"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  // One table row per turn (# t arm skill ...), its move in the parameters, in order.
  std::istringstream in(r.out);
  std::vector<std::string> turned;
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    std::string index, start, arm, skill;
    if (row >> index >> start >> arm >> skill && skill == "Turn") turned.push_back(line);
  }
  ASSERT_EQ(turned.size(), 3u) << r.out;
  EXPECT_NE(turned[0].find(" R: +90 deg"), std::string::npos) << turned[0];
  EXPECT_NE(turned[1].find(" U: +90 deg"), std::string::npos) << turned[1];
  EXPECT_NE(turned[2].find(" F': -90 deg"), std::string::npos) << turned[2];
}

TEST(PlanCli, JsonOutputParsesWithItsMembers) {
  const auto r = run_cli("plan --moves \"R2 L\" --strategy fixed --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["moves"], "R2 L");
  EXPECT_EQ(j["strategy"], "fixed");
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_TRUE(j.contains("planning_time_ms"));
  EXPECT_EQ(j["turns"], 2);
  for (const char* key : {"planning_time_ms", "solver_time_ms"}) {
    const double ms = j[key];
    EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << key << " " << ms;
  }
  // The steps: numbered in order, by arm 1 or 2, the Turn steps doing the moves in order, one
  // Grasp per gripper closure, the last one ending at the estimated time.
  std::vector<std::string> turned;
  int grasps = 0;
  double end_s = 0.0;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const auto& step = j["steps"][i];
    EXPECT_EQ(step["index"], i);
    EXPECT_TRUE(step["arm"] == 1 || step["arm"] == 2) << step.dump();
    if (step["skill"] == "Turn") turned.push_back(step["turn"]["move"]);
    grasps += step["skill"] == "Grasp" ? 1 : 0;
    EXPECT_GE(step["start_s"].get<double>(), 0.0) << step.dump();
    EXPECT_GT(step["duration_s"].get<double>(), 0.0) << step.dump();
    end_s = std::max(end_s, step["start_s"].get<double>() + step["duration_s"].get<double>());
  }
  EXPECT_EQ(turned, (std::vector<std::string>{"R2", "L"}));
  EXPECT_EQ(grasps, j["gripper_closures"].get<int>());
  EXPECT_NEAR(end_s, j["estimated_time_s"].get<double>(), 1e-6);
  // One candidate solution (the moves were given): the chosen one, nothing saved.
  EXPECT_EQ(j["co_optimization"]["candidates"], 1);
  EXPECT_EQ(j["co_optimization"]["shortest_moves"], "R2 L");
  EXPECT_DOUBLE_EQ(j["co_optimization"]["saving_s"].get<double>(), 0.0);
}

TEST(PlanCli, BadInputIsAClearError) {
  auto r = run_cli("plan --moves \"R Q\"");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Q"), std::string::npos) << r.out;
  r = run_cli("plan --facelets UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBU");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
  r = run_cli("plan");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("--facelets"), std::string::npos) << r.out;
}

}  // namespace
