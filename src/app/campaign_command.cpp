// `bimanip campaign`: runs many seeded solves with drawn faults in parallel processes (each a
// `bimanip run` of this same executable, so a failed run is reproduced by its own command line),
// and `bimanip campaign merge`: combines the shards of a campaign (app/campaign.hpp).

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/campaign.hpp"
#include "app/commands.hpp"
#include "app/status_line.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::app {
namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  CampaignSpec spec;
  std::string classes = "all";
  std::string shard = "1/1";
  int jobs = 0;
  std::string out_dir;
  bool json = false;
  bool keep_all = false;
  bool resume = false;
  bool video = false;        // each run records runs/seed-N/video.mp4
  double video_speed = 1.0;  // its sim seconds per video second
};

std::vector<sim::FaultClass> parse_classes(const std::string& text) {
  if (text == "all") {
    const auto all = sim::all_fault_classes();
    return {all.begin(), all.end()};
  }
  std::vector<sim::FaultClass> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(sim::parse_fault_class(item));
  if (out.empty()) throw std::invalid_argument("--fault-classes: empty list");
  return out;
}

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::optional<nlohmann::json> read_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a torn summary is no summary
  }
}

std::string last_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("error: ", 0) == 0) last = line.substr(7);
  return last;
}

// The bulky logs of a solved run go (its video too: a campaign's videos are of its failures);
// its summary, events and faults stay.
void prune(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n == "wrench.csv" || n == "truth.csv" || e.path().extension() == ".ppm" || n == "video.mp4")
      fs::remove(e);
  }
}

CampaignFile read_campaign_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("campaign: cannot read '" + path.string() + "'");
  try {
    return read_campaign(nlohmann::json::parse(in), path.string());
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + ": not valid JSON: " + e.what());
  }
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, path);
}

struct Child {
  RunSpec spec;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point deadline;
  bool killed = false;
};

class Campaign {
 public:
  Campaign(const CampaignOptions& o, const std::string& exe)
      : o_(o),
        exe_(exe),
        dir_(o.out_dir),
        shard_(parse_shard(o.shard)),
        status_(std::cerr, isatty(STDERR_FILENO) == 1) {}

  int run() {
    const std::vector<RunSpec> runs =
        resumed() ? runs_left(done_, o_.spec, shard_) : plan_runs(o_.spec, shard_);
    records_ = done_.records;
    planned_ = plan_runs(o_.spec, shard_).size();
    const Eigen::Isometry3d home =
        robot::load_cell_model(robot::default_cell_path()).T_world_cube_home;
    const int jobs =
        o_.jobs > 0 ? o_.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::cerr << fmt::format(
        "campaign: {} runs (shard {}{}), {} at a time, in {}\n", runs.size(), o_.shard,
        records_.empty() ? "" : fmt::format(", {} done before", records_.size()), jobs,
        dir_.string());
    std::size_t next = 0;
    while (next < runs.size() || !running_.empty()) {
      while (next < runs.size() && static_cast<int>(running_.size()) < jobs)
        start(runs[next++], home);
      reap();
      check_deadlines();
      show_progress();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    status_.clear();
    const nlohmann::json c = save();
    if (o_.json)
      std::cout << c.dump(2) << '\n';
    else
      std::cout << campaign_table(c);
    return c["totals"]["silent"].get<int>() == 0 ? 0 : 3;
  }

 private:
  // --resume with a campaign.json in the directory: its records count, its runs are not redone.
  bool resumed() {
    const fs::path path = dir_ / "campaign.json";
    if (!o_.resume || !fs::exists(path)) return false;
    done_ = read_campaign_file(path);
    return true;
  }

  void start(const RunSpec& r, const Eigen::Isometry3d& home) {
    const fs::path dir = dir_ / run_dir(r);
    fs::create_directories(dir);
    std::ofstream(dir / "faults.yaml") << sim::draw_faults(r.fault_class, r.seed, home);
    std::vector<std::string> args{exe_,
                                  "run",
                                  "--seed",
                                  std::to_string(r.seed),
                                  "--faults",
                                  (dir / "faults.yaml").string(),
                                  "--out",
                                  dir.string(),
                                  "--max-sim-time",
                                  fmt::format("{}", o_.spec.max_sim_time_s),
                                  "--max-wall-time",
                                  fmt::format("{}", o_.spec.max_wall_time_s)};
    if (!o_.spec.faults_path.empty()) {
      args.emplace_back("--config");
      args.push_back(o_.spec.faults_path);
    }
    if (o_.video) {
      args.insert(args.end(), {"--video", (dir / "video.mp4").string(), "--video-speed",
                               fmt::format("{}", o_.video_speed)});
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (dir / "run.log").string();
    std::cout.flush();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("campaign: fork failed");
    if (pid == 0) {  // the child: only async-signal-safe calls until exec
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
    // The child's own wall-time budget ends it, named; this one, a minute later, kills a hang.
    const auto limit = std::chrono::duration<double>(o_.spec.max_wall_time_s + 60.0);
    running_.push_back(
        {r, pid,
         std::chrono::steady_clock::now() +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit)});
  }

  void reap() {
    for (auto it = running_.begin(); it != running_.end();) {
      int status = 0;
      if (waitpid(it->pid, &status, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      finish(*it, status);
      it = running_.erase(it);
    }
  }

  void check_deadlines() {
    const auto now = std::chrono::steady_clock::now();
    for (Child& c : running_)
      if (!c.killed && now >= c.deadline) {
        kill(c.pid, SIGKILL);
        c.killed = true;
      }
  }

  void finish(const Child& c, int status) {
    const fs::path dir = dir_ / run_dir(c.spec);
    ProcessEnd end;
    end.exited = WIFEXITED(status);
    end.code = end.exited ? WEXITSTATUS(status) : WTERMSIG(status);
    end.killed_for_time = c.killed;
    end.last_error = last_error_line(dir / "run.log");
    const RunRecord r = classify(c.spec, end, read_summary(dir / "summary.json"));
    if (r.outcome == Outcome::Solved && !o_.keep_all) prune(dir);
    records_.push_back(r);
    sim_s_ += r.sim_time_s;
    status_.print(
        fmt::format("[{}/{}] seed {} ({}): {}{}", records_.size(), planned_, r.spec.seed,
                    sim::name(r.spec.fault_class), name(r.outcome),
                    r.outcome == Outcome::Solved
                        ? fmt::format(", {:.1f} s sim", r.sim_time_s)
                        : fmt::format(" at {} / {} / {}: {}", r.stage, r.skill, r.guard, r.cause)));
    save();  // after every run: an interrupted campaign keeps what it measured
  }

  // On a terminal: runs done of planned, solved, which seeds run now, and the rate (the runs'
  // sim seconds per wall second, all jobs together), 4 times a second. In a log the per-run lines
  // above are the progress.
  void show_progress() {
    if (!status_.terminal()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_status_) return;
    next_status_ = now + std::chrono::milliseconds(250);
    std::string seeds;
    for (const Child& c : running_)
      seeds += fmt::format("{}{}", seeds.empty() ? "" : " ", c.spec.seed);
    const double wall_s = std::chrono::duration<double>(now - started_).count();
    const auto solved = std::count_if(records_.begin(), records_.end(), [](const RunRecord& r) {
      return r.outcome == Outcome::Solved;
    });
    status_.show(
        fmt::format("campaign: {}/{} done, {} solved | running seed {} | {:.0f} s | {:.1f} "
                    "sim s per wall s",
                    records_.size(), planned_, solved, seeds.empty() ? "-" : seeds, wall_s,
                    wall_s > 0 ? sim_s_ / wall_s : 0.0));
  }

  nlohmann::json save() {
    nlohmann::json c = campaign_json(o_.spec, shard_, records_);
    write_atomically(dir_ / "campaign.json", c.dump(2) + "\n");
    return c;
  }

  const CampaignOptions& o_;
  std::string exe_;
  fs::path dir_;
  Shard shard_;
  std::vector<Child> running_;
  CampaignFile done_;
  std::vector<RunRecord> records_;
  std::size_t planned_ = 0;  // the shard's runs, done before or not
  StatusLine status_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now(), next_status_;
  double sim_s_ = 0.0;  // sim time of the runs done by this process
};

int run_merge(const std::vector<std::string>& dirs, const std::string& out_dir, bool json,
              bool complete) {
  std::vector<CampaignFile> shards;
  for (const std::string& d : dirs)
    shards.push_back(read_campaign_file(fs::path(d) / "campaign.json"));
  const nlohmann::json merged = merge_campaigns(shards, complete);
  if (!out_dir.empty()) {
    fs::create_directories(out_dir);
    write_atomically(fs::path(out_dir) / "campaign.json", merged.dump(2) + "\n");
  }
  if (json)
    std::cout << merged.dump(2) << '\n';
  else
    std::cout << campaign_table(merged);
  return merged["totals"]["silent"].get<int>() == 0 ? 0 : 3;
}

}  // namespace

void add_campaign_commands(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "campaign",
      "Fault campaign: many seeded solves, each with the faults of one class drawn from its seed; "
      "solved rates with Wilson 95% intervals, every failure with its reproducing command");
  auto o = std::make_shared<CampaignOptions>();
  sub->add_option("--runs", o->spec.runs, "Number of runs (default 100)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->spec.seed,
                  "Seed of the first run; run r has seed S + r (default 1)");
  sub->add_option("--fault-classes", o->classes,
                  "Comma-separated fault classes, or all (default): none, base_error, hand_eye, "
                  "ft, camera, jaw_friction, cube_mechanics, jams, cube_pose; run r has class "
                  "r mod the list's length");
  sub->add_option("--faults", o->spec.faults_path,
                  "Sim config YAML under every run's drawn faults (each run's --config)");
  sub->add_option("--shard", o->shard, "Run only the i-th of K disjoint ranges of runs (i/K)");
  sub->add_option("--jobs", o->jobs, "Parallel runs (default: the cores)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out_dir, "Campaign directory (campaign.json, runs/seed-N/)");
  sub->add_option("--max-sim-time", o->spec.max_sim_time_s, "Each run's sim-time budget in s (900)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-wall-time", o->spec.max_wall_time_s,
                  "Each run's wall-time budget in s (300); a run 60 s past it is killed as hung")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", o->json, "Print campaign.json instead of the table");
  sub->add_flag("--resume", o->resume,
                "Keep the runs DIR/campaign.json already has (same campaign and shard) and do "
                "the others");
  sub->add_flag("--keep-all", o->keep_all,
                "Keep the bulky logs (wrench.csv, truth.csv, images, videos) of solved runs too");
  sub->add_flag("--video", o->video,
                "Each run records runs/seed-N/video.mp4 (bimanip run --video); solved runs' "
                "videos are pruned unless --keep-all");
  sub->add_option("--video-speed", o->video_speed,
                  "Sim seconds per second of the runs' videos (default 1)")
      ->check(CLI::PositiveNumber);
  on_run(sub, [o] {
    if (o->out_dir.empty()) throw std::invalid_argument("campaign: --out DIR is required");
    o->spec.classes = parse_classes(o->classes);
    return Campaign(*o, self_executable()).run();
  });

  auto* merge = sub->add_subcommand(
      "merge", "Combine the shards of one campaign into what the unsharded campaign gives");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged_out = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  merge->add_option("dirs", *dirs, "The shards' campaign directories")->required();
  merge->add_option("--out", *merged_out, "Write the merged campaign.json into this directory");
  merge->add_flag("--json", *json, "Print the merged campaign.json instead of the table");
  on_run(merge, [dirs, merged_out, json] { return run_merge(*dirs, *merged_out, *json, true); });

  auto* report = sub->add_subcommand(
      "report", "The table (or JSON) of the runs done so far, of one campaign or its shards");
  auto report_dirs = std::make_shared<std::vector<std::string>>();
  auto report_json = std::make_shared<bool>(false);
  report->add_option("dirs", *report_dirs, "Campaign directories")->required();
  report->add_flag("--json", *report_json, "Print the JSON instead of the table");
  on_run(report,
         [report_dirs, report_json] { return run_merge(*report_dirs, "", *report_json, false); });
}

}  // namespace bimanip::app
