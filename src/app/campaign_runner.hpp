#pragma once
// Running a campaign's runs (`bimanip campaign`, `bimanip bench run`): each run a child process
// `bimanip run --seed N --faults DIR/runs/seed-N/faults.yaml ...` of this same executable, `jobs`
// at a time, each with its own wall-time budget and a kill a minute past it (a hang is recorded
// as one). campaign.json is rewritten after every run, so an interrupted campaign keeps what it
// measured; a solved run's bulky logs are pruned (its summary, plan, events and faults stay).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/campaign.hpp"

namespace bimanip::app {

struct CampaignRunOptions {
  CampaignSpec spec;
  std::string shard = "1/1";
  int jobs = 0;  // parallel runs; 0: the cores
  std::string out_dir;
  bool keep_all = false;
  bool resume = false;       // keep the runs out_dir/campaign.json already has
  bool video = false;        // each run records runs/seed-N/video.mp4
  double video_speed = 1.0;  // its sim seconds per video second
};

// Runs the shard's runs and returns the campaign.json it wrote.
nlohmann::json run_campaign(const CampaignRunOptions& options);

// A run's summary.json (or plan.json); none when missing or torn.
[[nodiscard]] std::optional<nlohmann::json> read_summary(const std::filesystem::path& path);
[[nodiscard]] CampaignFile read_campaign_file(const std::filesystem::path& path);
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace bimanip::app
