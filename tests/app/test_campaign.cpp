// The fault campaign's bookkeeping: shards, outcomes, intervals, the report and its merge.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "app/campaign.hpp"

namespace bimanip::app {
namespace {

using sim::FaultClass;

CampaignSpec spec(int runs) {
  CampaignSpec s;
  s.runs = runs;
  s.seed = 100;
  s.classes = {FaultClass::None, FaultClass::BaseError, FaultClass::Jams};
  return s;
}

// Textbook values of Wilson's 95% score interval.
TEST(Campaign, WilsonIntervalsMatchTheirTextbookValues) {
  EXPECT_NEAR(wilson(5, 10).low, 0.2366, 1e-4);
  EXPECT_NEAR(wilson(5, 10).high, 0.7634, 1e-4);
  EXPECT_NEAR(wilson(0, 10).low, 0.0, 1e-12);
  EXPECT_NEAR(wilson(0, 10).high, 0.2775, 1e-4);
  EXPECT_NEAR(wilson(10, 10).low, 0.7225, 1e-4);
  EXPECT_NEAR(wilson(10, 10).high, 1.0, 1e-12);
  EXPECT_NEAR(wilson(497, 500).low, 0.9825, 1e-4);
  EXPECT_EQ(wilson(0, 0).high, 1.0);  // no runs: nothing is known
}

TEST(Campaign, ShardsAreDisjointContiguousAndCoverTheCampaign) {
  const CampaignSpec s = spec(10);
  const std::vector<RunSpec> whole = plan_runs(s);
  ASSERT_EQ(whole.size(), 10u);
  EXPECT_EQ(whole[4].seed, 104u);
  EXPECT_EQ(whole[4].fault_class, FaultClass::BaseError);  // 4 mod 3 classes
  for (int k : {1, 3, 4, 10, 13}) {
    std::vector<int> seen;
    for (int i = 1; i <= k; ++i)
      for (const RunSpec& r : plan_runs(s, {i, k})) seen.push_back(r.index);
    ASSERT_EQ(seen.size(), 10u) << k << " shards";
    for (int i = 0; i < 10; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i) << k << " shards";
  }
}

TEST(Campaign, AShardIsWrittenIOverK) {
  EXPECT_EQ(parse_shard("2/8").index, 2);
  EXPECT_EQ(parse_shard("2/8").count, 8);
  for (const char* bad : {"0/3", "4/3", "2", "a/b", "1/3x", "-1/3"}) {
    try {
      (void)parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

nlohmann::json summary(bool solved) {
  nlohmann::json s = {{"success", solved},
                      {"solved_truth", solved},
                      {"sim_time_s", 701.5},
                      {"turns_done", 21},
                      {"turn_limits",
                       {{"peak_internal_force_n", 18.0},
                        {"peak_turn_torque_nm", 7.5},
                        {"jams_detected", 3},
                        {"jams_recovered", 3}}},
                      {"final_checks", {{"solved", solved}, {"layers_aligned", true}, {"on_post", true}}}};
  return s;
}

ProcessEnd exited(int code) { return {true, code, false, ""}; }

TEST(Campaign, EveryWayARunEndsHasItsOutcome) {
  const RunSpec r{0, 100, FaultClass::None};
  const RunRecord solved = classify(r, exited(0), summary(true));
  EXPECT_EQ(solved.outcome, Outcome::Solved);
  EXPECT_DOUBLE_EQ(solved.sim_time_s, 701.5);
  EXPECT_EQ(solved.jams_recovered, 3);

  nlohmann::json failed = summary(false);
  failed["failure"] = {{"stage", "execute"}, {"skill", "Turn"}, {"guard", "jam_not_freed"},
                       {"cause", "the layer did not move"}};
  const RunRecord f = classify(r, exited(3), failed);
  EXPECT_EQ(f.outcome, Outcome::Failed);
  EXPECT_EQ(f.skill, "Turn");
  EXPECT_EQ(f.guard, "jam_not_freed");
  EXPECT_FALSE(silent(f.outcome));

  nlohmann::json denied = summary(false);
  denied["success"] = true;  // the run believed it succeeded
  const RunRecord d = classify(r, exited(3), denied);
  EXPECT_EQ(d.outcome, Outcome::DeniedByTruth);
  EXPECT_EQ(d.guard, "solved");
  EXPECT_TRUE(silent(d.outcome));

  EXPECT_EQ(classify(r, exited(3), std::nullopt).outcome, Outcome::NoSummary);
  EXPECT_EQ(classify(r, {true, 1, false, "cannot open"}, std::nullopt).cause, "cannot open");
  EXPECT_EQ(classify(r, {true, 1, false, ""}, std::nullopt).outcome, Outcome::Error);
  const RunRecord crashed = classify(r, {false, 11, false, ""}, std::nullopt);
  EXPECT_EQ(crashed.outcome, Outcome::Crashed);
  EXPECT_EQ(crashed.exit_code, -11);
  EXPECT_EQ(classify(r, {false, 9, true, ""}, std::nullopt).outcome, Outcome::Hung);
  for (Outcome o : {Outcome::NoSummary, Outcome::Error, Outcome::Crashed, Outcome::Hung})
    EXPECT_TRUE(silent(o)) << name(o);
}

// A campaign's records, by index, with some failures.
std::vector<RunRecord> records(const CampaignSpec& s, Shard shard = {}) {
  std::vector<RunRecord> out;
  for (const RunSpec& r : plan_runs(s, shard)) {
    nlohmann::json sum = summary(r.index % 4 != 3);
    if (r.index % 4 == 3) sum["failure"] = {{"stage", "execute"}, {"guard", "contact"}};
    out.push_back(classify(r, exited(r.index % 4 == 3 ? 3 : 0), sum));
  }
  return out;
}

TEST(Campaign, TheReportCountsPerClassAndNamesEveryFailure) {
  const CampaignSpec s = spec(12);
  const nlohmann::json c = campaign_json(s, {}, records(s));
  EXPECT_EQ(c["totals"]["runs"], 12);
  EXPECT_EQ(c["totals"]["solved"], 9);
  EXPECT_EQ(c["totals"]["outcomes"]["failed"], 3);
  EXPECT_EQ(c["totals"]["silent"], 0);
  ASSERT_EQ(c["classes"].size(), 3u);
  EXPECT_EQ(c["classes"][0]["class"], "none");  // runs 0, 3, 6, 9 (of which 3 fails)
  EXPECT_EQ(c["classes"][0]["solved"], 3);
  ASSERT_EQ(c["failures"].size(), 3u);
  EXPECT_EQ(c["failures"][0]["seed"], 103);
  EXPECT_EQ(c["failures"][0]["reproduce"],
            "bimanip run --seed 103 --faults runs/seed-103/faults.yaml --max-sim-time 900 --out "
            "runs/seed-103");
  EXPECT_NE(campaign_table(c).find("seed 103 (none): failed at execute"), std::string::npos);
}

TEST(Campaign, ShardsMergedAreTheCampaignRunWhole) {
  const CampaignSpec s = spec(11);
  const nlohmann::json whole = campaign_json(s, {}, records(s));
  std::vector<CampaignFile> shards;
  for (int i = 3; i >= 1; --i)  // in any order, through their files
    shards.push_back(read_campaign(campaign_json(s, {i, 3}, records(s, {i, 3})), "shard"));
  EXPECT_EQ(merge_campaigns(shards), whole);
}

TEST(Campaign, AResumedCampaignDoesOnlyTheRunsItHasNoRecordOf) {
  const CampaignSpec s = spec(6);
  CampaignFile done = read_campaign(campaign_json(s, {}, records(s)), "done");
  done.records.erase(done.records.begin() + 2, done.records.begin() + 4);  // runs 2 and 3 lost
  const std::vector<RunSpec> left = runs_left(done, s, {});
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].index, 2);
  EXPECT_EQ(left[1].index, 3);
  CampaignSpec other = s;
  other.runs = 7;
  EXPECT_THROW((void)runs_left(done, other, {}), std::invalid_argument);
  EXPECT_THROW((void)runs_left(done, s, {1, 2}), std::invalid_argument);
}

TEST(Campaign, AMergeRefusesMissingTwiceCountedAndForeignRuns) {
  const CampaignSpec s = spec(6);
  const CampaignFile one = read_campaign(campaign_json(s, {1, 2}, records(s, {1, 2})), "a");
  const CampaignFile two = read_campaign(campaign_json(s, {2, 2}, records(s, {2, 2})), "b");
  const auto refuses = [](const std::vector<CampaignFile>& shards, const std::string& what) {
    try {
      (void)merge_campaigns(shards);
      ADD_FAILURE() << "merged: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refuses({one}, "run 3 (seed 103) is missing");
  EXPECT_EQ(merge_campaigns({one}, false)["totals"]["runs"], 3);  // a report of what is done
  refuses({one, two, one}, "is in two shards");
  CampaignFile other = two;
  other.spec.seed = 7;
  refuses({one, other}, "different campaigns");
  try {
    (void)read_campaign(nlohmann::json{{"spec", 1}}, "bad.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace bimanip::app
