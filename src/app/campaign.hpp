#pragma once
// The fault campaign (`bimanip campaign`): many seeded solves, each with the faults of one class
// drawn from its seed, and what they add up to. This file is the campaign's bookkeeping, apart
// from running processes (campaign_command.cpp): which runs a shard owns, what a finished run's
// exit status and summary say it was, and the report (rates with their Wilson intervals, every
// failure with what reproduces it). A report depends only on the runs' records, so shards merged
// give exactly the report of the campaign run whole.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/sim/fault_draw.hpp"

namespace bimanip::app {

struct CampaignSpec {
  int runs = 100;
  std::uint64_t seed = 1;                // run r has seed `seed + r`
  std::vector<sim::FaultClass> classes;  // run r has class classes[r % size]
  std::string faults_path;               // laid under every run's drawn faults (optional)
  double max_sim_time_s = 900.0;
  double max_wall_time_s = 300.0;
  std::vector<std::string> run_args;  // on every run's command line (`bench run`: --strategy)
};

// `i/K`: the i-th (1-based) of K contiguous, disjoint ranges of the campaign's runs.
struct Shard {
  int index = 1, count = 1;
};
// Throws std::invalid_argument for anything but "i/K" with 1 <= i <= K.
[[nodiscard]] Shard parse_shard(const std::string& text);

struct RunSpec {
  int index = 0;
  std::uint64_t seed = 0;
  sim::FaultClass fault_class = sim::FaultClass::None;
};
[[nodiscard]] std::vector<RunSpec> plan_runs(const CampaignSpec& spec, Shard shard = {});

// What a run was. The last five are the silent kinds: a run must never end in one of them.
enum class Outcome {
  Solved,         // exit 0, the ground truth agrees
  Failed,         // exit 3 with a named stage and guard
  DeniedByTruth,  // the run believed it succeeded; the final check says otherwise
  NoSummary,      // exit 3 without summary.json, or a summary naming no failure
  Error,          // exit 1: an error message instead of a run
  Crashed,        // killed by a signal
  Hung,           // past the wall-time limit and killed
};
[[nodiscard]] const char* name(Outcome o);
[[nodiscard]] bool silent(Outcome o);

struct RunRecord {
  RunSpec spec;
  Outcome outcome = Outcome::NoSummary;
  int exit_code = -1;  // or the signal, negated
  std::string stage, skill, guard, cause;
  double sim_time_s = 0.0;
  int turns = 0, jams_detected = 0, jams_recovered = 0;
  double peak_internal_force_n = 0.0, peak_turn_torque_nm = 0.0;
};

// How a run's process ended.
struct ProcessEnd {
  bool exited = false;
  int code = 0;  // exit code, or the signal when !exited
  bool killed_for_time = false;
  std::string last_error;  // the last "error: ..." line it printed
};

// The record of a finished run from how its process ended and its summary.json (if any).
[[nodiscard]] RunRecord classify(const RunSpec& spec, const ProcessEnd& end,
                                 const std::optional<nlohmann::json>& summary);

struct Interval {
  double low = 0.0, high = 1.0;
};
// Wilson's score interval for k successes of n at z (1.96: 95%).
[[nodiscard]] Interval wilson(int k, int n, double z = 1.96);

// The run's directory, relative to the campaign's, and the command that reproduces the run
// from the campaign's directory.
[[nodiscard]] std::string run_dir(const RunSpec& r);
[[nodiscard]] std::string reproduce_command(const CampaignSpec& spec, const RunSpec& r);

// campaign.json: the spec and shard, every record (by run index), the totals, per class, the sim
// time of the solved runs, and the failures. Records of runs not yet done are simply absent.
[[nodiscard]] nlohmann::json campaign_json(const CampaignSpec& spec, Shard shard,
                                           std::vector<RunRecord> records);
[[nodiscard]] std::string campaign_table(const nlohmann::json& campaign);

// Reads campaign.json back (throws std::invalid_argument naming the file and the key).
struct CampaignFile {
  CampaignSpec spec;
  Shard shard;
  std::vector<RunRecord> records;
};
[[nodiscard]] CampaignFile read_campaign(const nlohmann::json& j, const std::string& source);
// The runs of `spec`'s shard that `done` (the campaign.json found in its directory) has no record
// of, to resume an interrupted campaign; throws std::invalid_argument when `done` is of another
// campaign or shard.
[[nodiscard]] std::vector<RunSpec> runs_left(const CampaignFile& done, const CampaignSpec& spec,
                                             Shard shard);

// The shards of one campaign combined: throws std::invalid_argument when their specs differ, a
// run appears twice, or (`complete`) a run of the campaign is missing. Not `complete`: the report
// of the runs done so far (an interrupted campaign, shards still running).
[[nodiscard]] nlohmann::json merge_campaigns(const std::vector<CampaignFile>& shards,
                                             bool complete = true);

}  // namespace bimanip::app
