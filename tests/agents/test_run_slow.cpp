// `bimanip run --seed 1` end to end (about 450 s of sim time, ~35 s of wall time): localize,
// solve (20 moves), plan (32 transfers), execute every skill on the MuJoCo cell and end with the
// cube solved by the simulator's ground truth, back on its post.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace bimanip::test
