#pragma once
// `bimanip bench run`'s figures (issue 17): per seed, the executed robot time beside the plan's
// estimate of it, the plan's size (moves, quarter turns, transfers, re-grasps) and where the
// time went by skill; then means and worst cases over the solved runs. Built from each run's
// summary.json and plan.json alone, so a campaign directory gives the same table again.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bimanip::app {

struct RunBenchInput {
  std::uint64_t seed = 0;
  std::string outcome;  // the campaign's name for how the run ended ("solved", "failed", ...)
  std::optional<nlohmann::json> summary, plan;
};

// Throws std::invalid_argument naming the seed and key when a summary lacks a figure it needs.
[[nodiscard]] nlohmann::json run_bench_json(const std::vector<RunBenchInput>& runs,
                                            const std::string& strategy);
[[nodiscard]] std::string run_bench_table(const nlohmann::json& bench);

}  // namespace bimanip::app
