// `bimanip plan` end to end.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../app/cli_runner.hpp"

namespace {

using bimanip::test::run_cli;

TEST(PlanCli, MovesGiveATableWithTheSummary) {
  const auto r = run_cli("plan --moves \"R U F'\"");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* text : {"3 turns", "estimated robot time", "gripper closures", "re-grasps",
                           "planning time", "Turn"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(PlanCli, JsonOutputParsesWithItsMembers) {
  const auto r = run_cli("plan --moves \"R2 L\" --strategy fixed --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["moves"], "R2 L");
  EXPECT_EQ(j["strategy"], "fixed");
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_TRUE(j.contains("planning_time_ms"));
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
