// `bimanip campaign`: runs many seeded solves with drawn faults in parallel processes
// (app/campaign_runner.hpp), and `bimanip campaign merge`: combines the shards of a campaign
// (app/campaign.hpp).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/campaign.hpp"
#include "app/campaign_runner.hpp"
#include "app/commands.hpp"

namespace bimanip::app {
namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  CampaignRunOptions run;
  std::string classes = "all";
  bool json = false;
};

std::vector<sim::FaultClass> parse_classes(const std::string& text) {
  if (text == "all") {
    const auto all = sim::all_fault_classes();
    return {all.begin(), all.end()};
  }
  std::vector<sim::FaultClass> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(sim::parse_fault_class(item));
  if (out.empty()) throw std::invalid_argument("--fault-classes: empty list");
  return out;
}

int run_merge(const std::vector<std::string>& dirs, const std::string& out_dir, bool json,
              bool complete) {
  std::vector<CampaignFile> shards;
  for (const std::string& d : dirs)
    shards.push_back(read_campaign_file(fs::path(d) / "campaign.json"));
  const nlohmann::json merged = merge_campaigns(shards, complete);
  if (!out_dir.empty()) {
    fs::create_directories(out_dir);
    write_atomically(fs::path(out_dir) / "campaign.json", merged.dump(2) + "\n");
  }
  if (json)
    std::cout << merged.dump(2) << '\n';
  else
    std::cout << campaign_table(merged);
  return merged["totals"]["silent"].get<int>() == 0 ? 0 : 3;
}

}  // namespace

void add_campaign_commands(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "campaign",
      "Fault campaign: many seeded solves, each with the faults of one class drawn from its seed; "
      "solved rates with Wilson 95% intervals, every failure with its reproducing command");
  auto o = std::make_shared<CampaignOptions>();
  sub->add_option("--runs", o->run.spec.runs, "Number of runs (default 100)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->run.spec.seed,
                  "Seed of the first run; run r has seed S + r (default 1)");
  sub->add_option("--fault-classes", o->classes,
                  "Comma-separated fault classes, or all (default): none, base_error, hand_eye, "
                  "ft, camera, jaw_friction, cube_mechanics, jams, cube_pose; run r has class "
                  "r mod the list's length");
  sub->add_option("--faults", o->run.spec.faults_path,
                  "Sim config YAML under every run's drawn faults (each run's --config)");
  auto cube_pose = std::make_shared<std::string>();
  sub->add_option("--cube-pose", *cube_pose,
                  "Every run's `run --cube-pose`: random starts each run's cube on the table at "
                  "its seed's pose (the cube_pose class's post offset is then not used)");
  sub->add_option("--shard", o->run.shard, "Run only the i-th of K disjoint ranges of runs (i/K)");
  sub->add_option("--jobs", o->run.jobs, "Parallel runs (default: the cores)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", o->run.out_dir, "Campaign directory (campaign.json, runs/seed-N/)");
  sub->add_option("--max-sim-time", o->run.spec.max_sim_time_s,
                  "Each run's sim-time budget in s (900)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-wall-time", o->run.spec.max_wall_time_s,
                  "Each run's wall-time budget in s (300); a run 60 s past it is killed as hung")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", o->json, "Print campaign.json instead of the table");
  sub->add_flag("--resume", o->run.resume,
                "Keep the runs DIR/campaign.json already has (same campaign and shard) and do "
                "the others");
  sub->add_flag("--keep-all", o->run.keep_all,
                "Keep the bulky logs (wrench.csv, truth.csv, images, videos) of solved runs too");
  sub->add_flag("--video", o->run.video,
                "Each run records runs/seed-N/video.mp4 (bimanip run --video); solved runs' "
                "videos are pruned unless --keep-all");
  sub->add_option("--video-speed", o->run.video_speed,
                  "Sim seconds per second of the runs' videos (default 1)")
      ->check(CLI::PositiveNumber);
  on_run(sub, [o, cube_pose] {
    if (o->run.out_dir.empty()) throw std::invalid_argument("campaign: --out DIR is required");
    if (!cube_pose->empty()) o->run.spec.run_args = {"--cube-pose", *cube_pose};
    o->run.spec.classes = parse_classes(o->classes);
    const nlohmann::json c = run_campaign(o->run);
    if (o->json)
      std::cout << c.dump(2) << '\n';
    else
      std::cout << campaign_table(c);
    return c["totals"]["silent"].get<int>() == 0 ? 0 : 3;
  });

  auto* merge = sub->add_subcommand(
      "merge", "Combine the shards of one campaign into what the unsharded campaign gives");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged_out = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  merge->add_option("dirs", *dirs, "The shards' campaign directories")->required();
  merge->add_option("--out", *merged_out, "Write the merged campaign.json into this directory");
  merge->add_flag("--json", *json, "Print the merged campaign.json instead of the table");
  on_run(merge, [dirs, merged_out, json] { return run_merge(*dirs, *merged_out, *json, true); });

  auto* report = sub->add_subcommand(
      "report", "The table (or JSON) of the runs done so far, of one campaign or its shards");
  auto report_dirs = std::make_shared<std::vector<std::string>>();
  auto report_json = std::make_shared<bool>(false);
  report->add_option("dirs", *report_dirs, "Campaign directories")->required();
  report->add_flag("--json", *report_json, "Print the JSON instead of the table");
  on_run(report,
         [report_dirs, report_json] { return run_merge(*report_dirs, "", *report_json, false); });
}

}  // namespace bimanip::app
