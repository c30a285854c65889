#include "app/run_summary_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "app/gnuplot.hpp"
#include "bimanip/agents/plan_execution.hpp"

namespace bimanip::app {
namespace {

// ecp1 -> 0, ecp2 -> 1, else -1 (the MP, the VSP).
int arm_of(const std::string& process) {
  if (process == "ecp1") return 0;
  if (process == "ecp2") return 1;
  return -1;
}

std::string skills_block(const std::vector<std::pair<std::string, std::array<double, 2>>>& kinds) {
  std::string out = "$skills << EOD\n";
  for (const auto& [kind, t] : kinds) out += fmt::format("{} {:.3f} {:.3f}\n", kind, t[0], t[1]);
  return out + "EOD\n";
}

// One line per turn: index, move, peak internal force, peak turn torque.
std::string turns_block(const nlohmann::json& turns) {
  std::string out = "$turns << EOD\n";
  for (const auto& t : turns)
    out += fmt::format("{} {} {:.3f} {:.4f}\n", t.value("index", 0), t.value("move", "?"),
                       t.value("peak_internal_force_n", 0.0), t.value("peak_turn_torque_nm", 0.0));
  return out + "EOD\n";
}

}  // namespace

std::vector<std::pair<std::string, std::array<double, 2>>> skill_time_by_kind(
    const std::vector<std::string>& events) {
  std::vector<std::pair<std::string, std::array<double, 2>>> kinds;
  const auto slot = [&kinds](const std::string& kind) -> std::array<double, 2>& {
    auto it =
        std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.first == kind; });
    if (it == kinds.end()) it = kinds.insert(kinds.end(), {kind, {0.0, 0.0}});
    return it->second;
  };
  std::map<std::pair<int, long long>, std::pair<std::string, double>> open;  // (arm, id) -> start
  double last_t = 0.0;  // the log's last event, where an unfinished skill stops counting
  if (!events.empty()) {
    const auto e = nlohmann::json::parse(events.back(), nullptr, false);
    if (e.is_object()) last_t = e.value("t", 0.0);
  }
  for (const std::string& line : events) {
    const bool start = line.find(R"("event":"skill_start")") != std::string::npos;
    const bool end = !start && line.find(R"("event":"skill_end")") != std::string::npos;
    if (!start && !end) continue;
    const auto e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object()) continue;
    const int arm = arm_of(e.value("process", ""));
    const double t = e.value("t", 0.0);
    if (arm < 0) continue;
    const auto key = std::make_pair(arm, e.value("id", -1LL));
    if (start) {
      open[key] = {e.value("skill", "?"), t};
      slot(e.value("skill", "?"));  // listed in the order the run first used them
    } else if (const auto it = open.find(key); it != open.end()) {
      slot(it->second.first)[arm] += t - it->second.second;
      open.erase(it);
    }
  }
  for (const auto& [key, started] : open) slot(started.first)[key.first] += last_t - started.second;
  return kinds;
}

std::string write_run_summary_plot(const std::filesystem::path& dir, const nlohmann::json& summary,
                                   const std::vector<std::string>& events) {
  const agents::PlanExecutionOptions limits;
  const nlohmann::json turns = summary.value("turns", nlohmann::json::array());
  const std::string title =
      fmt::format("seed {}: {}, {:.1f} s of sim time, {} turns", summary.value("seed", 0),
                  summary.value("success", false) ? "solved" : "NOT solved",
                  summary.value("sim_time_s", 0.0), turns.size());
  std::string s = gnuplot_png_header("summary.png", 900, 1000) +
                  skills_block(skill_time_by_kind(events)) + turns_block(turns) +
                  "set multiplot layout 3,1 title \"" + gnuplot_quote(title) + "\"\n" +
                  // Headroom above the highest bar for the key.
                  "set style fill solid 1.0 border -1\nset yrange [0:*]\n"
                  "set offsets graph 0, graph 0, graph 0.3, 0\nset key top left noopaque\n"
                  // Robot time by skill kind: each arm's bar.
                  "set title 'robot time by skill kind (sim s, each arm)'\n"
                  "set ylabel 's'\nset style data histograms\n"
                  "set style histogram clustered gap 1\nset boxwidth 0.9 relative\n"
                  "plot $skills using 2:xtic(1) lc rgb '#1e5ac8' title 'arm1', \\\n"
                  "  '' using 3 lc rgb '#c82828' title 'arm2'\n";
  // The turns: one bar each, labelled by its move, the limit dashed.
  const auto turn_panel = [&](int column, const std::string& what, const std::string& unit,
                              double limit, const std::string& limit_label) {
    return fmt::format(
        "set title '{}'\nset ylabel '{}'\nset xlabel 'turn'\nset boxwidth 0.7\n"
        "set xrange [0.3:{}]\n"
        "plot $turns using 1:{}:xtic(sprintf(\"%d\\n%s\", $1, strcol(2))) with boxes "
        "lc rgb '#5a8c5a' title '{}', \\\n"
        "  {} with lines dt 2 lw 2 lc rgb '#c82828' title '{}'\n",
        what, unit, std::max<std::size_t>(turns.size(), 1) + 0.7, column, what, limit, limit_label);
  };
  if (turns.empty()) {
    s += "set title 'no turns'\nunset key\nset xrange [0:1]\nset yrange [0:1]\n"
         "set label 1 'the run turned no face' at 0.5, 0.5 center\nplot -1 notitle\n"
         "unset label 1\nplot -1 notitle\n";
  } else {
    s += turn_panel(3, "peak internal force per turn", "N", limits.internal_force_limit_n,
                    fmt::format("{:g} N limit", limits.internal_force_limit_n));
    s += turn_panel(4, "peak turn torque per turn", "N m", limits.turn_torque_limit_nm,
                    fmt::format("{:g} N m limit (set-point {:g} N m)", limits.turn_torque_limit_nm,
                                limits.turn_torque_nm));
  }
  s += "unset multiplot\n";
  run_gnuplot((dir / "summary.gp").string(), s);
  return (dir / "summary.png").string();
}

}  // namespace bimanip::app
