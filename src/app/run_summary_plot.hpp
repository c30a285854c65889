#pragma once
// A run's summary.png, drawn by gnuplot (app/gnuplot.hpp) with its data in summary.gp beside it:
// the robot time of each skill kind, per arm (from the event log's skill starts and ends), and
// each turn's peak internal force and peak turn torque (summary.json's `turns`) against the
// limits the run holds them to.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bimanip::app {

// Sim seconds each arm spent in each kind of skill ("reach" -> {arm1, arm2}): every skill_start
// of an ECP to its skill_end, or to the log's last event for a skill the run left unfinished.
std::vector<std::pair<std::string, std::array<double, 2>>> skill_time_by_kind(
    const std::vector<std::string>& events);

// Writes DIR/summary.gp and DIR/summary.png from the run's summary (summary.json's content) and
// event log (events.jsonl's lines); returns the PNG's path. Throws std::runtime_error if
// gnuplot is missing or fails.
std::string write_run_summary_plot(const std::filesystem::path& dir, const nlohmann::json& summary,
                                   const std::vector<std::string>& events);

}  // namespace bimanip::app
