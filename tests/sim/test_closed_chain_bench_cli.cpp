// End-to-end: `bimanip bench closed-chain` (issue 6's claim, its sweep and its plots). Its own
// executable with the label `bench`: the whole sweep is 22 closed-chain runs, 12 s in the
// release build but 4 min under the sanitizers, which skip it (the layers it drives have their
// own tests there).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../app/cli_runner.hpp"
#include "../app/media_checks.hpp"

namespace {

// Rows of a CSV with a header, as column name -> text.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) names = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) row[names[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The paper's claim and its plots: position-force keeps the closed chain's internal force low
// and completes; pure position control builds several times more; the sweep grows with the
// error; the turner's torque rises to the set-point during the jam.
TEST(SimCli, ClosedChainBenchAndPlots) {
  const std::string dir = testing::TempDir() + "closed_chain_plots";
  const auto r = bimanip::test::run_cli("bench closed-chain --json --plots " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* c : {"position", "position_force"}) {
    for (const char* k : {"peak_force_n", "rms_force_n", "peak_torque_nm", "completed"})
      EXPECT_TRUE(j[c].contains(k)) << c << "." << k;
  }
  // The default error: -2 mm along arm2's base x and 0.5 deg of pitch (the axis that loads the
  // chain), named in the JSON with its effect.
  EXPECT_EQ(j["error"]["angle_axis"], "pitch");
  EXPECT_DOUBLE_EQ(j["error"]["position_mm"].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(j["error"]["angle_deg"].get<double>(), 0.5);
  const double pf = j["position_force"]["peak_force_n"], p = j["position"]["peak_force_n"];
  EXPECT_TRUE(j["position_force"]["completed"].get<bool>());
  EXPECT_TRUE(j["position"]["completed"].get<bool>());
  EXPECT_LT(pf, 20.0);
  EXPECT_GE(p, 5.0 * pf);  // the rigid chain carries the calibration error: the paper's claim

  // Drawn by gnuplot from the CSVs, by the scripts kept beside them: both controllers' series in
  // their colours; the wrench's x y z in theirs over the shaded phases.
  using bimanip::test::count_colour;
  using bimanip::test::png_pixels;
  using bimanip::test::png_size;
  EXPECT_EQ(png_size(dir + "/calibration_sweep.png"), std::make_pair(900, 360));
  EXPECT_EQ(png_size(dir + "/turn_wrench.png"), std::make_pair(900, 720));
  for (const char* gp : {"/calibration_sweep.gp", "/turn_wrench.gp"})
    EXPECT_TRUE(std::ifstream(dir + gp).good()) << gp;
  const auto sweep_px = png_pixels(dir + "/calibration_sweep.png");
  EXPECT_GT(count_colour(sweep_px, {200, 40, 40}), 300);  // position
  EXPECT_GT(count_colour(sweep_px, {30, 90, 200}), 300);  // position-force
  const auto wrench_px = png_pixels(dir + "/turn_wrench.png");
  for (const std::array<int, 3> c : {std::array{200, 40, 40}, {40, 150, 40}, {30, 90, 200}})
    EXPECT_GT(count_colour(wrench_px, c), 300) << c[0] << " " << c[1] << " " << c[2];
  EXPECT_GT(count_colour(wrench_px, {250, 215, 180}, 6), 2000);  // the turn phase's band
  auto sweep = read_csv(dir + "/calibration_sweep.csv");
  ASSERT_EQ(sweep.size(), 11u);
  EXPECT_EQ(std::stod(sweep.back()["error_mm"]), -5.0);
  // Up to 2 mm / 0.5 deg both turns complete, the rigid chain's force grows with the error and
  // the compliant one stays under 20 N; from 1 mm / 0.25 deg on the rigid one carries 2x more.
  // Beyond, pitch puts the turner's jaws over 8.5 mm too deep (onto the middle layer) and the
  // turns fail under either controller.
  for (int i = 0; i <= 4; ++i) {
    auto& row = sweep[i];
    EXPECT_EQ(row["position_force_completed"], "1") << row["error_mm"];
    EXPECT_EQ(row["position_completed"], "1") << row["error_mm"];
    EXPECT_LT(std::stod(row["position_force_peak_force_n"]), 20.0) << row["error_mm"];
    if (i >= 2) {
      EXPECT_GT(std::stod(row["position_peak_force_n"]),
                2.0 * std::stod(row["position_force_peak_force_n"]))
          << row["error_mm"];
      EXPECT_GT(std::stod(row["position_peak_force_n"]),
                std::stod(sweep[i - 1]["position_peak_force_n"]))
          << row["error_mm"];
    }
  }

  auto wrench = read_csv(dir + "/turn_wrench.csv");
  std::map<std::string, int> phase_samples;
  double max_tz_turn = 0.0;
  for (auto& row : wrench) {
    ++phase_samples[row["phase"]];
    if (row["phase"] == "turn")
      max_tz_turn = std::max(max_tz_turn, std::abs(std::stod(row["tz_nm"])));
  }
  for (const char* phase : {"approach", "grasp", "turn", "release"})
    EXPECT_GT(phase_samples[phase], 10) << phase;
  EXPECT_GT(max_tz_turn, 1.0);  // the turner pushes the jammed layer with its torque set-point
  EXPECT_LT(max_tz_turn, 4.0);
}

}  // namespace
