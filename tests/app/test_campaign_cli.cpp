// `bimanip campaign` end to end, on runs cut short by a 2 s sim-time budget (each ends failed at
// its first stage, named): a campaign's shards merged equal the campaign run whole, and a failed
// run's own command reproduces it exactly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_runner.hpp"

namespace bimanip::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bimanip-campaign-test-" + name);
  fs::remove_all(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kCampaign = "campaign --runs 3 --seed 40 --max-sim-time 2 --jobs 2 ";

TEST(CampaignCli, ShardsMergedEqualTheCampaignRunWhole) {
  const fs::path whole = fresh_dir("whole"), a = fresh_dir("shard1"), b = fresh_dir("shard2");
  const CliResult r = run_cli(kCampaign + "--out " + whole.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;  // failed runs, all named: none silent
  EXPECT_THAT(r.out, HasSubstr("all                  3      0"));
  EXPECT_EQ(run_cli(kCampaign + "--shard 1/2 --out " + a.string()).exit_code, 0);
  EXPECT_EQ(run_cli(kCampaign + "--shard 2/2 --out " + b.string()).exit_code, 0);
  const CliResult m = run_cli("campaign merge " + b.string() + " " + a.string() + " --json");
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json merged = nlohmann::json::parse(m.out);
  const nlohmann::json unsharded = nlohmann::json::parse(read(whole / "campaign.json"));
  EXPECT_EQ(merged, unsharded);
  EXPECT_EQ(unsharded["totals"]["outcomes"]["failed"], 3);
  EXPECT_EQ(unsharded["failures"][0]["guard"], "budget");
  // A shard alone is not the campaign.
  EXPECT_THAT(run_cli("campaign merge " + a.string()).out, HasSubstr("is missing"));
}

// An interrupted campaign, resumed, does the runs it has no record of and ends as if whole.
TEST(CampaignCli, AResumedCampaignEndsAsTheCampaignRunWhole) {
  const fs::path dir = fresh_dir("resume");
  ASSERT_EQ(run_cli(kCampaign + "--out " + dir.string()).exit_code, 0);
  const nlohmann::json whole = nlohmann::json::parse(read(dir / "campaign.json"));
  nlohmann::json cut = whole;
  cut["runs"].erase(1);  // as if killed during run 1
  std::ofstream(dir / "campaign.json") << cut.dump(2);
  const CliResult r = run_cli(kCampaign + "--resume --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("campaign: 1 runs (shard 1/1, 2 done before)"));
  EXPECT_EQ(nlohmann::json::parse(read(dir / "campaign.json")), whole);
  EXPECT_THAT(
      run_cli("campaign --runs 4 --seed 40 --max-sim-time 2 --resume --out " + dir.string()).out,
      HasSubstr("another campaign"));
}

TEST(CampaignCli, BadOptionsAreNamed) {
  const CliResult no_dir = run_cli("campaign --runs 2");
  EXPECT_EQ(no_dir.exit_code, 1);
  EXPECT_THAT(no_dir.out, HasSubstr("--out DIR is required"));
  const CliResult bad_class =
      run_cli("campaign --runs 2 --fault-classes none,gremlins --out " + fresh_dir("bad").string());
  EXPECT_EQ(bad_class.exit_code, 1);
  EXPECT_THAT(bad_class.out,
              HasSubstr("unknown fault class 'gremlins' (classes: none, base_error"));
  EXPECT_THAT(run_cli("campaign --runs 2 --shard 3/2 --out " + fresh_dir("bad").string()).out,
              HasSubstr("--shard: 3/2 needs 1 <= i <= K"));
  EXPECT_THAT(run_cli("campaign merge " + fresh_dir("nothing").string()).out,
              HasSubstr("cannot read"));
}

TEST(CampaignCli, AFailedRunIsReproducedByItsOwnCommand) {
  const fs::path dir = fresh_dir("replay");
  ASSERT_EQ(run_cli(kCampaign + "--fault-classes base_error --out " + dir.string()).exit_code, 0);
  const nlohmann::json c = nlohmann::json::parse(read(dir / "campaign.json"));
  const std::string command = c["failures"][1]["reproduce"];  // seed 41's
  ASSERT_EQ(command.rfind("bimanip run ", 0), 0u) << command;
  const fs::path run = dir / "runs/seed-41";
  EXPECT_TRUE(fs::exists(run / "faults.yaml"));
  EXPECT_THAT(read(run / "faults.yaml"), HasSubstr("base_error"));
  const std::string events = read(run / "events.jsonl");
  const std::string summary_failure =
      nlohmann::json::parse(read(run / "summary.json"))["failure"].dump();
  fs::remove(run / "events.jsonl");
  // The command as printed, from the campaign's directory (it exits 3: the run fails again).
  const std::string shell = "cd " + dir.string() + " && " + std::string(BIMANIP_CLI) +
                            command.substr(std::string("bimanip").size()) + " > /dev/null 2>&1";
  EXPECT_NE(std::system(shell.c_str()), 0);
  EXPECT_EQ(read(run / "events.jsonl"), events);
  EXPECT_EQ(nlohmann::json::parse(read(run / "summary.json"))["failure"].dump(), summary_failure);
}

// `--cube-pose random` goes on every run's command line, and its failures' commands (cut short by
// the budget: each run has found the cube on the table first).
TEST(CampaignCli, EveryRunStartsFromTheTableWithCubePoseRandom) {
  const fs::path dir = fresh_dir("table");
  ASSERT_EQ(run_cli(kCampaign + "--fault-classes none --cube-pose random --out " + dir.string())
                .exit_code,
            0);
  const nlohmann::json c = nlohmann::json::parse(read(dir / "campaign.json"));
  EXPECT_THAT(c["failures"][0]["reproduce"].get<std::string>(), HasSubstr("--cube-pose random"));
  const nlohmann::json s = nlohmann::json::parse(read(dir / "runs/seed-40/summary.json"));
  ASSERT_FALSE(s["stages"].empty());
  EXPECT_EQ(s["stages"][0]["name"], "find");
}

// `bench run` runs the seeds as a campaign of the nominal cell with the chosen planner, and lists
// each run; cut short by the budget here, none is solved and none has figures.
TEST(BenchRunCli, RunsEachSeedWithThePlannerAndTabulatesThem) {
  const fs::path dir = fresh_dir("bench-run");
  const CliResult r = run_cli(
      "bench run --seeds 40..41 --strategy fixed --max-sim-time 2 --jobs 2 "
      "--json --out " +
      dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json b = nlohmann::json::parse(read(dir / "bench-run.json"));
  EXPECT_EQ(b["strategy"], "fixed");
  EXPECT_EQ(b["runs"], 2);
  EXPECT_EQ(b["solved"], 0);
  EXPECT_EQ(b["seeds"][1]["seed"], 41);
  EXPECT_EQ(b["seeds"][1]["outcome"], "failed");
  EXPECT_TRUE(b["robot_time_s"].is_null());
  const nlohmann::json c = nlohmann::json::parse(read(dir / "campaign.json"));
  EXPECT_EQ(c["spec"]["fault_classes"][0], "none");
  // A failed run's own command runs it as the bench did: with its planner.
  EXPECT_THAT(c["failures"][0]["reproduce"].get<std::string>(), HasSubstr("--strategy fixed"));
  EXPECT_EQ(nlohmann::json::parse(read(dir / "runs/seed-40/summary.json"))["plan_strategy"],
            "fixed");
}

TEST(BenchRunCli, ABadSeedRangeIsNamed) {
  const CliResult r = run_cli("bench run --seeds 5..2 --out " + fresh_dir("bad-seeds").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("--seeds: 5..2 is empty"));
}

}  // namespace
}  // namespace bimanip::test
