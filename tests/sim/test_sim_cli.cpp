// End-to-end: the sim sub-commands of `bimanip`.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "../app/cli_runner.hpp"

namespace {

TEST(SimCli, SimTurnPrintsJsonAndCompletes) {
  const auto r = bimanip::test::run_cli("sim-turn --json");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"completed\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"peak_force_n\""), std::string::npos) << r.out;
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

TEST(SimCli, RenderWritesAnImage) {
  const std::string path = testing::TempDir() + "global.ppm";
  const auto r = bimanip::test::run_cli("sim-render --camera global --out " + path);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char magic[3] = {};
  ASSERT_EQ(std::fread(magic, 1, 2, f), 2u);
  std::fclose(f);
  EXPECT_STREQ(magic, "P6");
}

}  // namespace
