// One whole `bimanip run` in the default test set (about 540 s of sim time, ~20 s of wall time on
// an idle core): every plan step runs as a skill of the library, named in events.jsonl, the turns
// under position-force control, and the cube ends solved by the simulator's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/cli_runner.hpp"

namespace bimanip::test {
namespace {

TEST(RunSolve, Seed11EndsSolvedWithTheLibrarySkillsAndTheTurnsMeasured) {
  const auto dir = std::filesystem::temp_directory_path() / "bimanip-run-test-solve";
  std::filesystem::remove_all(dir);
  const auto r = run_cli("run --seed 11 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  // The stricter final check, one member each.
  for (const char* k : {"solved", "layers_aligned", "on_post"})
    EXPECT_TRUE(s["final_checks"][k].get<bool>()) << k << ": " << s["final_checks"].dump();
  EXPECT_LE(s["final_checks"]["worst_layer_deg"].get<double>(), 2.0);
  EXPECT_TRUE(s["final_checks"].contains("final_look_agrees"));
  // The solver got what the cameras read, and it was right.
  EXPECT_EQ(s["identify_source"], "vision");
  EXPECT_EQ(s["identify_misread_facelets"], 0);
  EXPECT_TRUE(s["final_vision_solved"].get<bool>()) << s["final_look"];
  ASSERT_GE(s["turns"].size(), 20U);
  for (const auto& t : s["turns"]) {
    EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
    // Measured by the controllers' wrenches: positive and finite (a turn that felt nothing, or
    // a NaN from the compensation, would show here).
    EXPECT_GT(t["peak_turn_torque_nm"].get<double>(), 0.0) << t.dump();
    EXPECT_TRUE(std::isfinite(t["peak_internal_force_n"].get<double>())) << t.dump();
  }
  for (const char* k :
       {"peak_internal_force_n", "peak_turn_torque_nm", "jams_detected", "jams_recovered"})
    EXPECT_TRUE(s["turn_limits"].contains(k)) << k;
  // The plan's estimate of the robot time is the truth within 10% (issue 17; seeds 1..20 of
  // `bench run` agree within 2%), and the time by skill adds up to the phases..
  const double robot_s = s["robot_time_s"].get<double>();
  EXPECT_NEAR(s["robot_time_estimated_s"].get<double>() / robot_s, 1.0, 0.1)
      << s["robot_time_estimated_s"] << " estimated, " << robot_s << " executed";
  double skills_s = 0;
  for (const auto& [name, k] : s["time_by_skill"]["skills"].items())
    skills_s += k["arm_s"].get<double>();
  EXPECT_NEAR(skills_s - s["time_by_skill"]["both_arms_s"].get<double>(),
              s["time_by_skill"]["phases_s"].get<double>(), 0.02 * robot_s);
  // The ECPs ran the library's skills, by name.
  std::set<std::string> started;
  std::ifstream events(dir / "events.jsonl");
  for (std::string line; std::getline(events, line);) {
    const auto e = nlohmann::json::parse(line);
    if (e["event"] == "skill_start") started.insert(e["skill"].get<std::string>());
  }
  EXPECT_EQ(started, (std::set<std::string>{"grasp", "lift", "move", "reach", "release", "turn"}));
}

}  // namespace
}  // namespace bimanip::test
