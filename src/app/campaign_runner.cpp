// Runs a campaign's runs as child processes of this same executable (each a `bimanip run`, so a
// failed run is reproduced by its own command line), a few at a time, and keeps campaign.json
// up to date after every run (app/campaign_runner.hpp).

#include "app/campaign_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/status_line.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::app {
namespace {

namespace fs = std::filesystem;

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string last_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("error: ", 0) == 0) last = line.substr(7);
  return last;
}

// The bulky logs of a solved run go (with its replay's frames and images, and its video: a
// campaign's videos are of its failures); its summary, events and faults stay.
void prune(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n == "wrench.csv" || n == "truth.csv" || n == "qpos.csv" || n == "cube.csv" ||
        n == "video.mp4" || e.path().extension() == ".ppm")
      fs::remove(e);
    if (n == "images") fs::remove_all(e);
  }
}

struct Child {
  RunSpec spec;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point deadline;
  bool killed = false;
};

class Campaign {
 public:
  Campaign(const CampaignRunOptions& o, const std::string& exe)
      : o_(o),
        exe_(exe),
        dir_(o.out_dir),
        shard_(parse_shard(o.shard)),
        status_(std::cerr, isatty(STDERR_FILENO) == 1) {}

  nlohmann::json run() {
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
    return save();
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
    args.insert(args.end(), o_.spec.run_args.begin(), o_.spec.run_args.end());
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

  const CampaignRunOptions& o_;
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

}  // namespace

std::optional<nlohmann::json> read_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a torn summary is no summary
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

nlohmann::json run_campaign(const CampaignRunOptions& options) {
  return Campaign(options, self_executable()).run();
}

}  // namespace bimanip::app
