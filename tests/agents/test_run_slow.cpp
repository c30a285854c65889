// `bimanip run --seed 1` end to end (about 330 s of sim time, ~40 s of wall time): localize,
// solve (18 moves), plan (24 transfers), execute every skill on the MuJoCo cell and end with the
// cube solved by the simulator's ground truth, back on its post. The same with the cube (and its
// post) 5 mm / 3 degrees off the handling pose: the first grasps are planned on the localized
// pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"

namespace bimanip::test {
namespace {

TEST(RunSlow, SeedOneEndsSolvedOnThePost) {
  const auto dir = std::filesystem::temp_directory_path() / "bimanip-run-test-seed1";
  std::filesystem::remove_all(dir);
  const auto r = run_cli("run --seed 1 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  EXPECT_GE(s["turns_done"].get<int>(), 20);
  for (const auto& t : s["turns"]) EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
  const auto& p = s["cube_position_truth_m"];
  EXPECT_NEAR(p[0].get<double>(), 0.0, 0.005);
  EXPECT_NEAR(p[1].get<double>(), 0.0, 0.005);
  EXPECT_NEAR(p[2].get<double>(), 1.2, 0.003);
}

TEST(RunSlow, CubeOffItsHandlingPoseIsLocalizedAndEndsSolvedOnItsPost) {
  const auto dir = std::filesystem::temp_directory_path() / "bimanip-run-test-cube-off";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // 4.9 mm and -3 degrees from the handling pose (0, 0, 1.2) m: the world pose of the cube.
  const auto config = dir / "cube-off.yaml";
  std::ofstream(config) << "cube: {position_m: [0.0035, -0.0035, 1.2], rpy_rad: [0, 0, "
                        << -3 * M_PI / 180 << "]}\n";
  const auto out = dir / "out";
  const auto r = run_cli("run --seed 11 --config " + config.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  for (const auto& t : s["turns"]) EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
  // Localized where it stands, not snapped to the handling pose ...
  EXPECT_NEAR(s["localize_error_m"].get<double>(), 0.0049, 0.001);
  EXPECT_NEAR(s["localize_error_rad"].get<double>(), 3 * M_PI / 180, 0.005);
  const auto& p = s["localized_position_m"];
  EXPECT_NEAR(p[0].get<double>(), 0.0035, 0.001);
  EXPECT_NEAR(p[1].get<double>(), -0.0035, 0.001);
  // ... the first grasp planned there: its jaw centre on the localized cube's face axis (turned
  // by the yaw), 3.3 mm off the same axis through the handling pose.
  std::ifstream plan_in(out / "plan.json");
  const nlohmann::json plan = nlohmann::json::parse(plan_in);
  const nlohmann::json* grasp = nullptr;
  for (const auto& step : plan["steps"])
    if (step["skill"] == "Grasp") {
      grasp = &step;
      break;
    }
  ASSERT_NE(grasp, nullptr);
  ASSERT_EQ((*grasp)["purpose"], "first grasp") << grasp->dump();
  const auto& a = (*grasp)["grasp"]["approach_world"];
  const auto& tool = (*grasp)["T_world_tool"]["position"];
  const double ax = a[0].get<double>(), ay = a[1].get<double>();
  const double yaw = std::remainder(std::atan2(ay, ax), M_PI / 2);
  EXPECT_NEAR(yaw, -3 * M_PI / 180, 0.005) << grasp->dump();
  // Distance of the tool point from the line through (cx, cy) along the approach.
  const auto off_axis = [&](double cx, double cy) {
    return std::abs((tool[0].get<double>() - cx) * ay - (tool[1].get<double>() - cy) * ax);
  };
  EXPECT_LT(off_axis(p[0].get<double>(), p[1].get<double>()), 1e-6) << grasp->dump();
  EXPECT_GT(off_axis(0.0, 0.0), 0.002) << grasp->dump();
  // ... and back on its post at the end (the post stands under the cube's start pose).
  const auto& q = s["cube_position_truth_m"];
  EXPECT_NEAR(q[0].get<double>(), 0.0035, 0.005);
  EXPECT_NEAR(q[1].get<double>(), -0.0035, 0.005);
  EXPECT_NEAR(q[2].get<double>(), 1.2, 0.003);
  EXPECT_TRUE(s["final_vision_solved"].get<bool>()) << s["final_look"];
}

// The run with a faults file, from the test's own directory: ends solved by ground truth.
nlohmann::json solved_with(const std::string& name, const std::string& yaml, int seed) {
  const auto dir = std::filesystem::temp_directory_path() / ("bimanip-run-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "faults.yaml") << yaml;
  const auto out = dir / "out";
  const auto r = run_cli("run --seed " + std::to_string(seed) + " --config " +
                         (dir / "faults.yaml").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  for (const auto& t : s["turns"]) EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
  return s;
}

TEST(RunSlow, JamsAreSeenInTheTorqueAndRecovered) {
  // Three turns in ten jam; a jammed layer needs 6 times the break-away torque, more than the
  // Turn's 2.5 N m: only a recovery frees it.
  const nlohmann::json s = solved_with("jams", "cube: {jam_probability: 0.3}\n", 2);
  EXPECT_GE(s["turn_limits"]["jams_recovered"].get<int>(), 1);
  EXPECT_EQ(s["turn_limits"]["jams_recovered"], s["turn_limits"]["jams_detected"]);
}

TEST(RunSlow, Arm2BaseOff2mmAndHalfADegreeEndsSolved) {
  // 1.97 mm and 0.50 degrees: the calibration no real cell beats, on the arm without the camera.
  (void)solved_with("base-arm2",
                    "faults: {base_error: {arm: arm2, position_m: [0.0012, -0.0012, 0.0010], "
                    "rpy_rad: [0.005, -0.004, 0.006]}}\n",
                    2);
}

// The cube 5 mm / 3 degrees off (campaign seed 48's cube_pose draw): the planned carry before turn
// 3 met the other arm where its release left it (57 N at the carrier's wrist); checked against the
// arm where it stands, it goes around it.
TEST(RunSlow, ACarryThatWouldMeetTheOtherArmGoesAroundIt) {
  const nlohmann::json s = solved_with(
      "carry",
      "cube: {position_m: [0.00305475887, -0.00395833908, 1.2], rpy_rad: [0, 0, -0.0523598776]}\n",
      48);
  EXPECT_GE(s["carries_rerouted"].get<int>(), 1);
}

// Half a degree of base error is 11 mm at the cube (1.3 m above the base): the hands sight the cube
// with their eye cameras before each approach and reach it where it is, in four directions on the
// arm without the localizing camera and one on the arm with it (which sees the cube 14.7 mm off).
TEST(RunSlow, EitherArmsBaseOffInAnyDirectionEndsSolved) {
  const char* errors[] = {
      "arm2, position_m: [0.002, 0, 0], rpy_rad: [0, 0, 0.0087]",
      "arm2, position_m: [0, 0.002, 0], rpy_rad: [0, 0.0087, 0]",
      "arm2, position_m: [0, 0, 0.002], rpy_rad: [0.0087, 0, 0]",
      "arm2, position_m: [-0.002, 0, 0], rpy_rad: [0, 0, -0.0087]",
      "arm1, position_m: [-0.0012, 0.0012, -0.0010], rpy_rad: [-0.005, 0.004, 0.006]"};
  int n = 0;
  for (const char* e : errors) {
    const nlohmann::json s = solved_with(
        "base-" + std::to_string(++n), std::string("faults: {base_error: {arm: ") + e + "}}\n", 11);
    EXPECT_TRUE(s["final_checks"]["on_post"].get<bool>()) << e;
  }
}

}  // namespace
}  // namespace bimanip::test
