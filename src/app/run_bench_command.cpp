// `bimanip bench run --seeds A..B`: the main job over seeds, nominal cell, each run a process of
// the campaign runner (app/campaign_runner.hpp); the table of app/run_bench.hpp from the runs'
// own summaries. `--strategy fixed` gives the fixed-rule baseline, executed the same way.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/campaign_runner.hpp"
#include "app/commands.hpp"
#include "app/run_bench.hpp"

namespace bimanip::app {
namespace {

struct RunBenchOptions {
  CampaignRunOptions run;
  std::string seeds = "1..20";
  std::string strategy = "optimal";
  bool json = false;
};

std::uint64_t parse_seed(std::string_view text, const std::string& whole) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument("--seeds: expected A..B or N, got '" + whole + "'");
  return v;
}

// "A..B" (inclusive) or "N": the campaign's first seed and its number of runs.
std::pair<std::uint64_t, int> parse_seed_range(const std::string& text) {
  const auto dots = text.find("..");
  const std::uint64_t a = parse_seed(text.substr(0, dots), text);
  const std::uint64_t b = dots == std::string::npos ? a : parse_seed(text.substr(dots + 2), text);
  if (b < a) throw std::invalid_argument("--seeds: " + text + " is empty (B < A)");
  if (b - a >= 100000) throw std::invalid_argument("--seeds: " + text + " is over 100000 runs");
  return {a, static_cast<int>(b - a + 1)};
}

int run_bench(const RunBenchOptions& o) {
  CampaignRunOptions run = o.run;
  std::tie(run.spec.seed, run.spec.runs) = parse_seed_range(o.seeds);
  run.spec.classes = {sim::FaultClass::None};
  run.spec.run_args = {"--strategy", o.strategy};
  const nlohmann::json campaign = run_campaign(run);
  std::vector<RunBenchInput> inputs;
  for (const auto& r : campaign.at("runs")) {
    RunBenchInput in;
    in.seed = r.at("seed").get<std::uint64_t>();
    in.outcome = r.at("outcome").get<std::string>();
    const std::filesystem::path dir =
        std::filesystem::path(run.out_dir) / run_dir(RunSpec{.seed = in.seed});
    in.summary = read_summary(dir / "summary.json");
    in.plan = read_summary(dir / "plan.json");
    inputs.push_back(std::move(in));
  }
  const nlohmann::json bench = run_bench_json(inputs, o.strategy);
  write_atomically(std::filesystem::path(run.out_dir) / "bench-run.json", bench.dump(2) + "\n");
  std::cout << (o.json ? bench.dump(2) + "\n" : run_bench_table(bench));
  return campaign.at("totals").at("silent").get<int>() == 0 ? 0 : 3;
}

}  // namespace

void add_run_bench_command(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "run",
      "The main job over seeds on the nominal cell: robot time beside the plan's estimate, the "
      "plan's size, and where the time goes by skill (one process per run)");
  auto o = std::make_shared<RunBenchOptions>();
  o->run.out_dir = "bench-run-out";
  sub->add_option("--seeds", o->seeds, "Seeds A..B (inclusive) or one seed N")
      ->capture_default_str();
  sub->add_option("--strategy", o->strategy,
                  "Manipulation planner: optimal, or fixed (the fixed-rule baseline)")
      ->check(CLI::IsMember({"optimal", "fixed"}))
      ->capture_default_str();
  sub->add_option("--jobs", o->run.jobs, "Parallel runs (default: the cores)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", o->run.out_dir,
                  "Directory of the runs (runs/seed-N/, campaign.json, bench-run.json)")
      ->capture_default_str();
  sub->add_option("--faults", o->run.spec.faults_path,
                  "Sim config YAML under every run (--config)");
  sub->add_option("--max-sim-time", o->run.spec.max_sim_time_s,
                  "Each run's sim-time budget in s (900)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-wall-time", o->run.spec.max_wall_time_s,
                  "Each run's wall-time budget in s (300)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--resume", o->run.resume, "Keep the runs the directory already has");
  sub->add_flag("--json", o->json, "Print bench-run.json instead of the table");
  on_run(sub, [o] { return run_bench(*o); });
}

}  // namespace bimanip::app
