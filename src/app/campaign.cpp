#include "app/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace bimanip::app {
namespace {

constexpr std::array<Outcome, 7> kOutcomes{
    Outcome::Solved, Outcome::Failed,  Outcome::DeniedByTruth, Outcome::NoSummary,
    Outcome::Error,  Outcome::Crashed, Outcome::Hung};

Outcome outcome_named(const std::string& text, const std::string& source) {
  for (Outcome o : kOutcomes)
    if (text == name(o)) return o;
  throw std::invalid_argument(source + ": runs[].outcome: unknown outcome '" + text + "'");
}

// The first of the final checks that failed, as the guard of a run the truth denies.
std::string failed_check(const nlohmann::json& summary) {
  if (!summary.contains("final_checks")) return "final_checks";
  for (const char* k : {"solved", "layers_aligned", "on_post"})
    if (!summary["final_checks"].value(k, false)) return k;
  return "final_checks";
}

void read_figures(const nlohmann::json& s, RunRecord& r) {
  r.sim_time_s = s.value("sim_time_s", 0.0);
  r.turns = s.value("turns_done", 0);
  if (s.contains("turn_limits")) {
    const nlohmann::json& t = s["turn_limits"];
    r.jams_detected = t.value("jams_detected", 0);
    r.jams_recovered = t.value("jams_recovered", 0);
    r.peak_internal_force_n = t.value("peak_internal_force_n", 0.0);
    r.peak_turn_torque_nm = t.value("peak_turn_torque_nm", 0.0);
  }
}

nlohmann::json spec_json(const CampaignSpec& spec, Shard shard) {
  nlohmann::json classes = nlohmann::json::array();
  for (sim::FaultClass c : spec.classes) classes.push_back(sim::name(c));
  nlohmann::json j = {{"runs", spec.runs},
                      {"seed", spec.seed},
                      {"fault_classes", classes},
                      {"faults", spec.faults_path},
                      {"max_sim_time_s", spec.max_sim_time_s},
                      {"max_wall_time_s", spec.max_wall_time_s},
                      {"shard", fmt::format("{}/{}", shard.index, shard.count)}};
  if (!spec.run_args.empty()) j["run_args"] = spec.run_args;  // absent from older campaigns
  return j;
}

nlohmann::json record_json(const RunRecord& r) {
  return {{"index", r.spec.index},
          {"seed", r.spec.seed},
          {"fault_class", sim::name(r.spec.fault_class)},
          {"outcome", name(r.outcome)},
          {"exit_code", r.exit_code},
          {"stage", r.stage},
          {"skill", r.skill},
          {"guard", r.guard},
          {"cause", r.cause},
          {"sim_time_s", r.sim_time_s},
          {"turns", r.turns},
          {"jams_detected", r.jams_detected},
          {"jams_recovered", r.jams_recovered},
          {"peak_internal_force_n", r.peak_internal_force_n},
          {"peak_turn_torque_nm", r.peak_turn_torque_nm}};
}

nlohmann::json rate_json(int solved, int runs) {
  const Interval w = wilson(solved, runs);
  return {{"runs", runs},
          {"solved", solved},
          {"rate", runs > 0 ? static_cast<double>(solved) / runs : 0.0},
          {"wilson95", {w.low, w.high}}};
}

nlohmann::json totals_json(const std::vector<RunRecord>& records) {
  int solved = 0;
  nlohmann::json outcomes = nlohmann::json::object();
  for (Outcome o : kOutcomes) outcomes[name(o)] = 0;
  int silent_runs = 0;
  for (const RunRecord& r : records) {
    solved += r.outcome == Outcome::Solved ? 1 : 0;
    silent_runs += silent(r.outcome) ? 1 : 0;
    outcomes[name(r.outcome)] = outcomes[name(r.outcome)].get<int>() + 1;
  }
  nlohmann::json t = rate_json(solved, static_cast<int>(records.size()));
  t["outcomes"] = outcomes;
  t["silent"] = silent_runs;
  return t;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Sim time, peak internal force and peak turn torque over the solved runs.
nlohmann::json solved_figures_json(const std::vector<RunRecord>& records) {
  std::vector<double> time, force, torque;
  for (const RunRecord& r : records) {
    if (r.outcome != Outcome::Solved) continue;
    time.push_back(r.sim_time_s);
    force.push_back(r.peak_internal_force_n);
    torque.push_back(r.peak_turn_torque_nm);
  }
  const auto stats = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return nlohmann::json{{"mean", v.empty() ? 0.0 : sum / static_cast<double>(v.size())},
                          {"median", quantile(v, 0.5)},
                          {"p95", quantile(v, 0.95)},
                          {"max", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
  };
  return {{"runs", time.size()},
          {"sim_time_s", stats(time)},
          {"peak_internal_force_n", stats(force)},
          {"peak_turn_torque_nm", stats(torque)}};
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string count = text.substr(slash + 1);
    s.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected i/K (for example 2/8), got '" + text + "'");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("--shard: " + text + " needs 1 <= i <= K");
  return s;
}

std::vector<RunSpec> plan_runs(const CampaignSpec& spec, Shard shard) {
  if (spec.classes.empty()) throw std::invalid_argument("a campaign needs a fault class");
  const auto bound = [&](int i) {
    return static_cast<int>(static_cast<long long>(spec.runs) * i / shard.count);
  };
  std::vector<RunSpec> runs;
  for (int r = bound(shard.index - 1); r < bound(shard.index); ++r)
    runs.push_back({r, spec.seed + static_cast<std::uint64_t>(r),
                    spec.classes[static_cast<std::size_t>(r) % spec.classes.size()]});
  return runs;
}

const char* name(Outcome o) {
  switch (o) {
    case Outcome::Solved:
      return "solved";
    case Outcome::Failed:
      return "failed";
    case Outcome::DeniedByTruth:
      return "denied_by_truth";
    case Outcome::NoSummary:
      return "no_summary";
    case Outcome::Error:
      return "error";
    case Outcome::Crashed:
      return "crashed";
    case Outcome::Hung:
      return "hung";
  }
  return "?";
}

bool silent(Outcome o) { return o != Outcome::Solved && o != Outcome::Failed; }

RunRecord classify(const RunSpec& spec, const ProcessEnd& end,
                   const std::optional<nlohmann::json>& summary) {
  RunRecord r;
  r.spec = spec;
  r.exit_code = end.exited ? end.code : -end.code;
  if (summary) read_figures(*summary, r);
  if (end.killed_for_time) {
    r.outcome = Outcome::Hung;
    r.cause = "killed past the wall-time limit";
  } else if (!end.exited) {
    r.outcome = Outcome::Crashed;
    r.cause = fmt::format("killed by signal {}", end.code);
  } else if (end.code == 1 || end.code == 2) {
    r.outcome = Outcome::Error;
    r.cause = end.last_error;
  } else if (!summary) {
    r.outcome = Outcome::NoSummary;
    r.cause = fmt::format("exit {} and no summary.json", end.code);
  } else if (summary->contains("failure")) {
    const nlohmann::json& f = (*summary)["failure"];
    r.outcome = end.code == 3 ? Outcome::Failed : Outcome::DeniedByTruth;
    r.stage = f.value("stage", "");
    r.skill = f.value("skill", "");
    r.guard = f.value("guard", "");
    r.cause = f.value("cause", "");
  } else if (end.code == 0 && summary->value("success", false) &&
             summary->value("solved_truth", false)) {
    r.outcome = Outcome::Solved;
  } else {
    // No failure named, yet not solved: the run believed it succeeded.
    r.outcome = Outcome::DeniedByTruth;
    r.stage = "final check";
    r.guard = failed_check(*summary);
    r.cause =
        fmt::format("the run reported success, exit {}, and the final check failed", end.code);
  }
  return r;
}

Interval wilson(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string run_dir(const RunSpec& r) { return fmt::format("runs/seed-{}", r.seed); }

std::string reproduce_command(const CampaignSpec& spec, const RunSpec& r) {
  std::string cmd = fmt::format("bimanip run --seed {}", r.seed);
  if (!spec.faults_path.empty()) cmd += " --config " + spec.faults_path;
  for (const std::string& a : spec.run_args) cmd += " " + a;
  return cmd + fmt::format(" --faults {0}/faults.yaml --max-sim-time {1} --out {0}", run_dir(r),
                           spec.max_sim_time_s);
}

nlohmann::json campaign_json(const CampaignSpec& spec, Shard shard,
                             std::vector<RunRecord> records) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.spec.index < b.spec.index; });
  nlohmann::json runs = nlohmann::json::array(), failures = nlohmann::json::array();
  std::map<sim::FaultClass, std::vector<RunRecord>> by_class;
  for (const RunRecord& r : records) {
    runs.push_back(record_json(r));
    by_class[r.spec.fault_class].push_back(r);
    if (r.outcome == Outcome::Solved) continue;
    nlohmann::json f = record_json(r);
    f["silent"] = silent(r.outcome);
    f["dir"] = run_dir(r.spec);
    f["reproduce"] = reproduce_command(spec, r.spec);
    failures.push_back(f);
  }
  nlohmann::json classes = nlohmann::json::array();
  for (sim::FaultClass c : spec.classes) {
    if (std::any_of(classes.begin(), classes.end(),
                    [c](const nlohmann::json& e) { return e["class"] == sim::name(c); }))
      continue;
    nlohmann::json e = totals_json(by_class[c]);
    e["class"] = sim::name(c);
    classes.push_back(e);
  }
  return {{"spec", spec_json(spec, shard)},
          {"runs_planned", plan_runs(spec, shard).size()},
          {"totals", totals_json(records)},
          {"classes", classes},
          {"solved_runs", solved_figures_json(records)},
          {"failures", failures},
          {"runs", runs}};
}

std::string campaign_table(const nlohmann::json& c) {
  std::string out = fmt::format("{:<16} {:>5} {:>6} {:>7}  {:<17} {:>6}\n", "fault class", "runs",
                                "solved", "rate", "Wilson 95%", "silent");
  const auto row = [&out](const std::string& label, const nlohmann::json& t) {
    const double lo = t["wilson95"][0], hi = t["wilson95"][1];
    out += fmt::format("{:<16} {:>5} {:>6} {:>6.1f}%  [{:5.1f}, {:5.1f}]%  {:>6}\n", label,
                       t["runs"].get<int>(), t["solved"].get<int>(), 100 * t["rate"].get<double>(),
                       100 * lo, 100 * hi, t["silent"].get<int>());
  };
  for (const nlohmann::json& e : c["classes"])
    if (e["runs"].get<int>() > 0) row(e["class"], e);
  row("all", c["totals"]);
  std::string outcomes;
  for (const auto& [k, v] : c["totals"]["outcomes"].items())
    outcomes += fmt::format("{}{} {}", outcomes.empty() ? "" : ", ", k, v.get<int>());
  out += "outcomes: " + outcomes + "\n";
  const nlohmann::json& s = c["solved_runs"];
  if (s["runs"].get<int>() == 0) out += "solved runs: none\n";
  if (s["runs"].get<int>() > 0)
    out += fmt::format(
        "solved runs: sim time mean {:.1f} s, median {:.1f}, p95 {:.1f}, max {:.1f}; worst "
        "internal "
        "force median {:.1f} N (max {:.1f}); worst turn torque median {:.2f} N m (max {:.2f})\n",
        s["sim_time_s"]["mean"].get<double>(), s["sim_time_s"]["median"].get<double>(),
        s["sim_time_s"]["p95"].get<double>(), s["sim_time_s"]["max"].get<double>(),
        s["peak_internal_force_n"]["median"].get<double>(),
        s["peak_internal_force_n"]["max"].get<double>(),
        s["peak_turn_torque_nm"]["median"].get<double>(),
        s["peak_turn_torque_nm"]["max"].get<double>());
  for (const nlohmann::json& f : c["failures"])
    out += fmt::format("{} seed {} ({}): {} at {} / {} / {}: {}\n    {}\n",
                       f["silent"].get<bool>() ? "SILENT" : "failed",
                       f["seed"].get<std::uint64_t>(), f["fault_class"].get<std::string>(),
                       f["outcome"].get<std::string>(), f["stage"].get<std::string>(),
                       f["skill"].get<std::string>(), f["guard"].get<std::string>(),
                       f["cause"].get<std::string>(), f["reproduce"].get<std::string>());
  return out;
}

CampaignFile read_campaign(const nlohmann::json& j, const std::string& source) {
  CampaignFile c;
  try {
    const nlohmann::json& s = j.at("spec");
    c.spec.runs = s.at("runs").get<int>();
    c.spec.seed = s.at("seed").get<std::uint64_t>();
    for (const nlohmann::json& k : s.at("fault_classes"))
      c.spec.classes.push_back(sim::parse_fault_class(k.get<std::string>()));
    c.spec.faults_path = s.at("faults").get<std::string>();
    c.spec.max_sim_time_s = s.at("max_sim_time_s").get<double>();
    c.spec.max_wall_time_s = s.at("max_wall_time_s").get<double>();
    if (s.contains("run_args")) c.spec.run_args = s.at("run_args").get<std::vector<std::string>>();
    c.shard = parse_shard(s.at("shard").get<std::string>());
    for (const nlohmann::json& r : j.at("runs")) {
      RunRecord rec;
      rec.spec = {r.at("index").get<int>(), r.at("seed").get<std::uint64_t>(),
                  sim::parse_fault_class(r.at("fault_class").get<std::string>())};
      rec.outcome = outcome_named(r.at("outcome").get<std::string>(), source);
      rec.exit_code = r.at("exit_code").get<int>();
      rec.stage = r.at("stage").get<std::string>();
      rec.skill = r.at("skill").get<std::string>();
      rec.guard = r.at("guard").get<std::string>();
      rec.cause = r.at("cause").get<std::string>();
      rec.sim_time_s = r.at("sim_time_s").get<double>();
      rec.turns = r.at("turns").get<int>();
      rec.jams_detected = r.at("jams_detected").get<int>();
      rec.jams_recovered = r.at("jams_recovered").get<int>();
      rec.peak_internal_force_n = r.at("peak_internal_force_n").get<double>();
      rec.peak_turn_torque_nm = r.at("peak_turn_torque_nm").get<double>();
      c.records.push_back(rec);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": not a campaign.json: " + e.what());
  }
  return c;
}

std::vector<RunSpec> runs_left(const CampaignFile& done, const CampaignSpec& spec, Shard shard) {
  if (spec_json(done.spec, done.shard) != spec_json(spec, shard))
    throw std::invalid_argument("campaign --resume: the directory holds another campaign (" +
                                spec_json(done.spec, done.shard).dump() + ", not " +
                                spec_json(spec, shard).dump() + ")");
  std::set<int> have;
  for (const RunRecord& r : done.records) have.insert(r.spec.index);
  std::vector<RunSpec> left;
  for (const RunSpec& r : plan_runs(spec, shard))
    if (have.count(r.index) == 0) left.push_back(r);
  return left;
}

nlohmann::json merge_campaigns(const std::vector<CampaignFile>& shards, bool complete) {
  if (shards.empty()) throw std::invalid_argument("campaign merge: no campaign given");
  const CampaignSpec& spec = shards.front().spec;
  const nlohmann::json want = spec_json(spec, {});
  std::vector<RunRecord> records;
  std::set<int> seen;
  for (const CampaignFile& s : shards) {
    if (spec_json(s.spec, {}) != want)
      throw std::invalid_argument("campaign merge: the shards are of different campaigns (" +
                                  spec_json(s.spec, {}).dump() + " against " + want.dump() + ")");
    for (const RunRecord& r : s.records) {
      if (!seen.insert(r.spec.index).second)
        throw std::invalid_argument(fmt::format("campaign merge: run {} (seed {}) is in two shards",
                                                r.spec.index, r.spec.seed));
      records.push_back(r);
    }
  }
  for (const RunSpec& r : plan_runs(spec))
    if (complete && seen.count(r.index) == 0)
      throw std::invalid_argument(fmt::format(
          "campaign merge: run {} (seed {}) is missing: a shard is absent or did not finish",
          r.index, r.seed));
  return campaign_json(spec, {}, std::move(records));
}

}  // namespace bimanip::app
