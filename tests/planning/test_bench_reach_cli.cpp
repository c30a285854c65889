// `bimanip bench reach --json`: the figures it promises, and a dense re-check that found nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"

namespace bimanip::test {
namespace {

TEST(BenchReachCli, PlansSeededPairsAndRechecksEveryPath) {
  const auto r = run_cli("bench reach --pairs 20 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"], 20);
  EXPECT_EQ(j["dense_check_collisions"], 0);
  EXPECT_GE(j["solved"].get<int>(), 19) << r.out;
  for (const char* k : {"planning_median_ms", "planning_p99_ms", "mean_path_length_rad",
                        "rrt_connect_median_ms", "mean_collision_checks"})
    EXPECT_TRUE(j[k].is_number()) << k;
  EXPECT_GT(j["mean_path_length_rad"].get<double>(), 0.0);
}

TEST(BenchReachCli, ABadOptionIsNamed) {
  const auto r = run_cli("bench reach --pairs 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("--pairs"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace bimanip::test
