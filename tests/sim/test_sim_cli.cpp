// End-to-end: the sim sub-commands of `bimanip`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../app/cli_runner.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "image_checks.hpp"

namespace {

TEST(SimCli, SimTurnPrintsJsonAndCompletes) {
  const auto r = bimanip::test::run_cli("sim-turn --json");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"completed\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"peak_force_n\""), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["controller"], "position");
  // The nominal config: no calibration error on arm2's base.
  EXPECT_EQ(j["base_error"]["arm"], "arm2");
  for (const char* key : {"position_m", "rpy_rad"}) {
    ASSERT_EQ(j["base_error"][key].size(), 3u) << key;
    for (const auto& v : j["base_error"][key]) EXPECT_EQ(v.get<double>(), 0.0) << key;
  }
  // Per phase: the peak is the larger arm's peak, at or above the RMS; the jaws and the turn
  // press on the cube, so both phases carry a force.
  for (const char* phase : {"grasp", "turn"}) {
    const auto& p = j[phase];
    const double peak = p["peak_force_n"], rms = p["rms_force_n"], torque = p["peak_torque_nm"];
    ASSERT_EQ(p["peak_force_per_arm_n"].size(), 2u) << phase;
    const double arm1 = p["peak_force_per_arm_n"][0], arm2 = p["peak_force_per_arm_n"][1];
    EXPECT_TRUE(std::isfinite(peak) && std::isfinite(torque)) << phase;
    EXPECT_DOUBLE_EQ(peak, std::max(arm1, arm2)) << phase;
    EXPECT_GT(rms, 0.0) << phase;
    EXPECT_LE(rms, peak) << phase;
    EXPECT_GT(torque, 0.0) << phase;
  }
}

TEST(SimCli, BadConfigKeyIsNamed) {
  const std::string path = testing::TempDir() + "bad_sim.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("faults: {camera: {noise: 3}}\n", f);
  std::fclose(f);
  const auto r = bimanip::test::run_cli("sim-turn --config " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("faults.camera.noise: unknown key"), std::string::npos) << r.out;
}

// The PPM has the camera's resolution and is what the cell's global camera renders in process:
// the cube's centre projects onto its F face, green.
TEST(SimCli, RenderWritesAnImage) {
  const std::string path = testing::TempDir() + "global.ppm";
  const auto r = bimanip::test::run_cli("sim-render --camera global --out " + path);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int width = 0, height = 0, max_value = 0;
  in >> magic >> width >> height >> max_value;
  in.get();  // the one whitespace byte before the pixels
  EXPECT_EQ(magic, "P6");
  ASSERT_EQ(max_value, 255);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  ASSERT_TRUE(in) << "fewer pixels than " << width << "x" << height;
  EXPECT_EQ(in.peek(), EOF) << "more pixels than " << width << "x" << height;

  namespace sim = bimanip::sim;
  sim::SimCell cell(bimanip::robot::load_cell_model(bimanip::robot::default_cell_path()),
                    sim::SimConfig{});
  bimanip::effector::CameraInfo info;
  const bimanip::effector::Image expected = cell.capture("global", &info);
  ASSERT_EQ(width, info.intrinsics.width);
  ASSERT_EQ(height, info.intrinsics.height);
  const std::string printed_size =
      std::to_string(width).append("x").append(std::to_string(height)).append(", fx");
  EXPECT_NE(r.out.find(printed_size), std::string::npos) << r.out;
  double abs_diff = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i)
    abs_diff += std::abs(static_cast<int>(rgb[i]) - static_cast<int>(expected.rgb[i]));
  EXPECT_LT(abs_diff / static_cast<double>(rgb.size()), 1.0);
  const auto uv = sim::test::project(info, cell.cube_truth().T_world_cube.translation());
  ASSERT_TRUE(uv.has_value());
  const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
  ASSERT_TRUE(u >= 0 && u < width && v >= 0 && v < height) << u << " " << v;
  const std::size_t at = (static_cast<std::size_t>(v) * width + u) * 3;
  EXPECT_TRUE(sim::test::green(rgb[at], rgb[at + 1], rgb[at + 2]))
      << int{rgb[at]} << " " << int{rgb[at + 1]} << " " << int{rgb[at + 2]};
}

}  // namespace
