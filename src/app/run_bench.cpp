#include "app/run_bench.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace bimanip::app {
namespace {

const nlohmann::json& member(const nlohmann::json& j, const char* key, std::uint64_t seed,
                             const char* file) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(fmt::format("bench run: seed {}: {} has no '{}'", seed, file, key));
  return j.at(key);
}

int quarter_turns(const nlohmann::json& turns) {
  double q = 0;
  for (const auto& t : turns) q += std::abs(t.at("planned_rad").get<double>()) / (M_PI / 2);
  return static_cast<int>(std::lround(q));
}

nlohmann::json seed_row(const RunBenchInput& r) {
  nlohmann::json row{{"seed", r.seed}, {"outcome", r.outcome}};
  if (!r.summary) return row;
  const nlohmann::json& s = *r.summary;
  const nlohmann::json& robot = member(s, "robot_time_s", r.seed, "summary.json");
  const double estimate = member(s, "plan_estimated_s", r.seed, "summary.json").get<double>();
  row["robot_time_s"] = robot;
  row["plan_estimated_s"] = estimate;
  // The estimated robot time: identify's end (known when planning) plus the plan's estimate.
  const double estimated_robot = s.value("robot_time_estimated_s", estimate);
  row["robot_time_estimated_s"] = estimated_robot;
  row["estimate_ratio"] = robot.is_number() && robot.get<double>() > 0
                              ? nlohmann::json(estimated_robot / robot.get<double>())
                              : nlohmann::json();
  row["identify_time_s"] = member(s, "identify_time_s", r.seed, "summary.json");
  row["quarter_turns"] = quarter_turns(member(s, "turns", r.seed, "summary.json"));
  const nlohmann::json& times = member(s, "time_by_skill", r.seed, "summary.json");
  nlohmann::json by_skill = nlohmann::json::object();
  for (const auto& [name, k] : times.at("skills").items()) by_skill[name] = k.at("arm_s");
  row["time_by_skill_s"] = by_skill;
  row["both_arms_s"] = times.at("both_arms_s");
  if (r.plan) {
    const nlohmann::json& g = member(*r.plan, "regrasps", r.seed, "plan.json");
    row["moves"] = member(*r.plan, "turns", r.seed, "plan.json");
    row["transfers"] = g.value("transfer", 0);
    row["regrasps"] = g.value("full", 0) + g.value("slide", 0) + g.value("handover", 0);
    row["gripper_closures"] = r.plan->value("gripper_closures", 0);
  }
  return row;
}

struct Stats {
  std::vector<double> v;
  [[nodiscard]] nlohmann::json json() const {
    if (v.empty()) return nullptr;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    double sum = 0;
    for (double x : s) sum += x;
    return {{"mean", sum / static_cast<double>(s.size())},
            {"median", s[s.size() / 2]},
            {"min", s.front()},
            {"max", s.back()}};
  }
};

}  // namespace

nlohmann::json run_bench_json(const std::vector<RunBenchInput>& runs, const std::string& strategy) {
  nlohmann::json rows = nlohmann::json::array();
  Stats robot, ratio, estimate;
  std::map<std::string, Stats> by_skill;
  int solved = 0;
  for (const RunBenchInput& r : runs) {
    nlohmann::json row = seed_row(r);
    if (r.outcome == "solved" && row.contains("robot_time_s") && row["robot_time_s"].is_number()) {
      ++solved;
      robot.v.push_back(row["robot_time_s"].get<double>());
      estimate.v.push_back(row["robot_time_estimated_s"].get<double>());
      if (row["estimate_ratio"].is_number()) ratio.v.push_back(row["estimate_ratio"].get<double>());
      for (const auto& [name, s] : row["time_by_skill_s"].items())
        by_skill[name].v.push_back(s.get<double>());
    }
    rows.push_back(std::move(row));
  }
  nlohmann::json skills = nlohmann::json::object();
  for (const auto& [name, s] : by_skill) skills[name] = s.json();
  return {{"strategy", strategy},
          {"runs", runs.size()},
          {"solved", solved},
          {"robot_time_s", robot.json()},
          {"robot_time_estimated_s", estimate.json()},
          {"estimate_ratio", ratio.json()},
          {"time_by_skill_s", skills},
          {"seeds", rows}};
}

std::string run_bench_table(const nlohmann::json& b) {
  std::string out = fmt::format("bench run ({} planner): {} of {} runs solved\n",
                                b.at("strategy").get<std::string>(), b.at("solved").get<int>(),
                                b.at("runs").get<int>());
  out += fmt::format("{:>6} {:>9} {:>9} {:>6} {:>5} {:>5} {:>5} {:>5}  {}\n", "seed", "robot s",
                     "est. s", "ratio", "moves", "qt", "xfer", "regr", "by skill (arm-s)");
  for (const auto& r : b.at("seeds")) {
    if (!r.contains("robot_time_s") || !r["robot_time_s"].is_number()) {
      out += fmt::format("{:>6} {}\n", r.at("seed").get<std::uint64_t>(),
                         r.at("outcome").get<std::string>());
      continue;
    }
    std::string skills;
    for (const auto& [name, s] : r.at("time_by_skill_s").items())
      skills += fmt::format("{} {:.0f}  ", name, s.get<double>());
    out += fmt::format(
        "{:>6} {:>9.1f} {:>9.1f} {:>6.2f} {:>5} {:>5} {:>5} {:>5}  {}{}\n",
        r.at("seed").get<std::uint64_t>(), r.at("robot_time_s").get<double>(),
        r.at("robot_time_estimated_s").get<double>(),
        r.value("estimate_ratio", nlohmann::json(0.0)).get<double>(), r.value("moves", 0),
        r.value("quarter_turns", 0), r.value("transfers", 0), r.value("regrasps", 0), skills,
        r.at("outcome") == "solved" ? std::string()
                                    : fmt::format("({})", r.at("outcome").get<std::string>()));
  }
  const auto line = [&](const char* label, const nlohmann::json& s) {
    if (s.is_null()) return;
    out += fmt::format("{}: mean {:.2f}, median {:.2f}, min {:.2f}, max {:.2f}\n", label,
                       s.at("mean").get<double>(), s.at("median").get<double>(),
                       s.at("min").get<double>(), s.at("max").get<double>());
  };
  line("robot time (s)", b.at("robot_time_s"));
  line("estimated robot time (s)", b.at("robot_time_estimated_s"));
  line("estimate / robot time", b.at("estimate_ratio"));
  for (const auto& [name, s] : b.at("time_by_skill_s").items())
    line(fmt::format("{} (arm-s)", name).c_str(), s);
  return out;
}

}  // namespace bimanip::app
