// End-to-end tests of `bimanip cell` and `bimanip bench kinematics`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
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
  EXPECT_THAT(pair["holder"].get<std::string>(), HasSubstr("f2@L/"));
  EXPECT_THAT(pair["turner"].get<std::string>(), HasSubstr("f1@R/"));
  // Both arms, as config/cell.yaml has them: read here with yaml-cpp, not the library's loader.
  const YAML::Node yaml = YAML::LoadFile(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml");
  ASSERT_EQ(yaml["units"]["angle"].as<std::string>(), "deg");
  const auto rad = [](const YAML::Node& deg) { return deg.as<double>() * M_PI / 180.0; };
  ASSERT_EQ(yaml["arms"].size(), 2u);
  for (std::size_t a = 0; a < 2; ++a) {
    const YAML::Node y = yaml["arms"][a];
    const auto& arm = j["arms"][a];
    EXPECT_EQ(arm["name"], y["name"].as<std::string>());
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(arm["T_world_base"]["xyz"][k].get<double>(), y["base"]["xyz"][k].as<double>(),
                  1e-12);
    ASSERT_EQ(arm["joints"].size(), y["joints"].size());
    for (std::size_t i = 0; i < y["joints"].size(); ++i) {
      const auto& joint = arm["joints"][i];
      const YAML::Node limits = y["joints"][i]["limits"];
      const std::string where = y["name"].as<std::string>() + " joint " + std::to_string(i + 1);
      EXPECT_EQ(joint["name"], y["joints"][i]["name"].as<std::string>()) << where;
      EXPECT_NEAR(joint["lower_rad"].get<double>(), rad(limits["lower"]), 1e-12) << where;
      EXPECT_NEAR(joint["upper_rad"].get<double>(), rad(limits["upper"]), 1e-12) << where;
      EXPECT_NEAR(joint["max_velocity_radps"].get<double>(), rad(limits["velocity"]), 1e-12)
          << where;
      EXPECT_NEAR(joint["max_acceleration_radps2"].get<double>(), rad(limits["acceleration"]),
                  1e-12)
          << where;
      EXPECT_DOUBLE_EQ(joint["max_effort_nm"].get<double>(), limits["effort"].as<double>())
          << where;
    }
  }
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
  EXPECT_EQ(j["poses"], 50);
  EXPECT_EQ(j["seed"], 3);
  for (const char* solver :
       {"closed_form", "numeric", "kdl_nr_jl", "kdl_lma", "grasp_feasibility"}) {
    const auto& f = j[solver];
    EXPECT_EQ(f["attempts"], std::string(solver) == "grasp_feasibility" ? 20 : 50) << solver;
    // A success (within the limits) is a reached pose; its error is under the 1e-6 m criterion.
    const double success = f["success_rate"], reached = f["reached_rate"];
    EXPECT_GE(success, 0.0) << solver;
    EXPECT_LE(success, reached) << solver;
    EXPECT_LE(reached, 1.0) << solver;
    const double error = f["max_error_m"];
    EXPECT_TRUE(std::isfinite(error) && error >= 0.0 && error <= 1e-6) << solver << " " << error;
    for (const char* key : {"mean_us", "p50_us", "p99_us"}) {
      const double t = f[key];
      EXPECT_TRUE(std::isfinite(t) && t >= 0.0) << solver << " " << key << " " << t;
    }
    EXPECT_LE(f["p50_us"].get<double>(), f["p99_us"].get<double>()) << solver;
  }
}

}  // namespace
}  // namespace bimanip::test
