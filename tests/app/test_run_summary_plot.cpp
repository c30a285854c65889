// A run's summary.png: robot time per skill kind and arm from the event log, and the turns'
// peaks against their limits, drawn by gnuplot with the data in summary.gp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/media_checks.hpp"
#include "app/run_summary_plot.hpp"

namespace bimanip::app {
namespace {

using ::testing::HasSubstr;

std::string event(double t, const std::string& process, const std::string& kind, int id,
                  const std::string& skill) {
  return nlohmann::json(
             {{"t", t}, {"process", process}, {"event", kind}, {"id", id}, {"skill", skill}})
      .dump();
}

const std::vector<std::string> kEvents = {
    event(1.0, "ecp1", "skill_start", 1, "reach"),
    event(1.0, "ecp2", "skill_start", 2, "reach"),
    event(3.5, "ecp1", "skill_end", 1, "reach"),
    event(4.0, "ecp2", "skill_end", 2, "reach"),
    event(4.0, "ecp1", "skill_start", 3, "grasp"),
    event(5.0, "ecp1", "skill_end", 3, "grasp"),
    event(5.0, "ecp2", "skill_start", 4, "turn"),  // never ends: counted to the last event
    event(6.5, "mp", "failure", 0, ""),
};

TEST(RunSummaryPlot, SkillTimeIsEachArmsStartToEndByKind) {
  const auto kinds = skill_time_by_kind(kEvents);
  ASSERT_EQ(kinds.size(), 3u);
  EXPECT_EQ(kinds[0].first, "reach");  // in the order the run first used them
  EXPECT_DOUBLE_EQ(kinds[0].second[0], 2.5);
  EXPECT_DOUBLE_EQ(kinds[0].second[1], 3.0);
  EXPECT_EQ(kinds[1].first, "grasp");
  EXPECT_DOUBLE_EQ(kinds[1].second[0], 1.0);
  EXPECT_DOUBLE_EQ(kinds[1].second[1], 0.0);
  EXPECT_EQ(kinds[2].first, "turn");
  EXPECT_DOUBLE_EQ(kinds[2].second[1], 1.5);
}

TEST(RunSummaryPlot, DrawsTheSkillsAndTheTurnsWithTheirData) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "summary_plot";
  std::filesystem::create_directories(dir);
  const nlohmann::json summary = {{"seed", 7},
                                  {"success", true},
                                  {"sim_time_s", 6.5},
                                  {"turns",
                                   {{{"index", 1},
                                     {"move", "R'"},
                                     {"peak_internal_force_n", 9.5},
                                     {"peak_turn_torque_nm", 1.2}},
                                    {{"index", 2},
                                     {"move", "U2"},
                                     {"peak_internal_force_n", 21.0},
                                     {"peak_turn_torque_nm", 2.7}}}}};
  const std::string png = write_run_summary_plot(dir, summary, kEvents);
  EXPECT_EQ(png, (dir / "summary.png").string());
  EXPECT_EQ(test::png_size(png), std::make_pair(900, 1000));
  std::ifstream in(dir / "summary.gp");
  std::stringstream gp;
  gp << in.rdbuf();
  EXPECT_THAT(gp.str(), HasSubstr("reach 2.500 3.000\n"));
  EXPECT_THAT(gp.str(), HasSubstr("1 R' 9.500 1.2000\n"));
  EXPECT_THAT(gp.str(), HasSubstr("2 U2 21.000 2.7000\n"));
  EXPECT_THAT(gp.str(), HasSubstr("15 N limit"));
  EXPECT_THAT(gp.str(), HasSubstr("2.5 N m limit"));
  // The bars: arm1's blue and arm2's red, the turns' green.
  const auto px = test::png_pixels(png);
  EXPECT_GT(test::count_colour(px, {30, 90, 200}), 500);
  EXPECT_GT(test::count_colour(px, {90, 140, 90}, 20), 500);
}

TEST(RunSummaryPlot, ARunWithoutTurnsStillGetsItsPicture) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "summary_plot_no_turns";
  std::filesystem::create_directories(dir);
  const nlohmann::json summary = {{"seed", 7}, {"success", false}, {"sim_time_s", 2.0}};
  EXPECT_EQ(test::png_size(write_run_summary_plot(dir, summary, kEvents)),
            std::make_pair(900, 1000));
}

}  // namespace
}  // namespace bimanip::app
