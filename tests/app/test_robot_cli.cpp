// End-to-end tests of `bimanip cell` and `bimanip bench kinematics`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;

TEST(RobotCli, CellJsonListsArmsAndTurnableFaces) {
  const auto r = run_cli("cell --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["arms"].size(), 2u);
  EXPECT_EQ(j["arms"][0]["name"], "arm1");
  EXPECT_EQ(j["arms"][0]["joints"].size(), 6u);
  EXPECT_TRUE(j["arms"][1]["closed_form_ik"].get<bool>());
  EXPECT_DOUBLE_EQ(j["cube"]["size_m"].get<double>(), 0.057);
  // At the handling pose the arms face R and L; U is out of their reach.
  EXPECT_GT(j["faces"]["R"]["feasible_pairs"].get<int>(), 0);
  EXPECT_GT(j["faces"]["L"]["feasible_pairs"].get<int>(), 0);
  EXPECT_EQ(j["faces"]["U"]["feasible_pairs"].get<int>(), 0);
  EXPECT_THAT(j["faces"]["U"]["example_failure"].get<std::string>(), HasSubstr("joint"));
  const auto& pair = j["faces"]["R"]["pairs"][0];
  EXPECT_EQ(pair["holder_arm"], "arm1");
  EXPECT_EQ(pair["turner_arm"], "arm2");
  EXPECT_THAT(pair["holder"].get<std::string>(), HasSubstr("f2 L"));
  EXPECT_THAT(pair["turner"].get<std::string>(), HasSubstr("f1 R"));
}

TEST(RobotCli, CubePoseTurnedAQuarterAboutZBringsFAndBToTheArms) {
  const auto r = run_cli("cell --json --cube-pose \"0 0 1.2 0 0 1.5707963267948966\"");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["faces"]["F"]["feasible_pairs"].get<int>(), 0);
  EXPECT_GT(j["faces"]["B"]["feasible_pairs"].get<int>(), 0);
  EXPECT_EQ(j["faces"]["R"]["feasible_pairs"].get<int>(), 0);
}

TEST(RobotCli, BadInputsAreNamed) {
  const auto pose = run_cli("cell --cube-pose \"0 0 1.2\"");
  EXPECT_EQ(pose.exit_code, 1);
  EXPECT_THAT(pose.out, HasSubstr("--cube-pose: expected 6 numbers"));
  const auto config = run_cli("cell --config /nonexistent.yaml");
  EXPECT_EQ(config.exit_code, 1);
  EXPECT_THAT(config.out, HasSubstr("/nonexistent.yaml: cannot open the file"));
}

TEST(RobotCli, BenchKinematicsJsonHasEverySolver) {
  const auto r = run_cli("bench kinematics --poses 50 --feasibility-checks 20 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* solver : {"closed_form", "numeric", "kdl_nr_jl", "kdl_lma"}) {
    ASSERT_TRUE(j.contains(solver)) << solver;
    for (const char* key : {"success_rate", "mean_us", "p99_us", "max_error_m"})
      EXPECT_TRUE(j[solver].contains(key)) << solver << " " << key;
  }
  EXPECT_DOUBLE_EQ(j["closed_form"]["success_rate"].get<double>(), 1.0);
  EXPECT_LT(j["closed_form"]["max_error_m"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace bimanip::test
