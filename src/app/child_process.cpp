#include "app/child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>

extern char** environ;  // NOLINT(readability-identifier-naming): POSIX's name

namespace bimanip::app {
namespace {

// posix_spawn's attributes and file actions, released however the spawn ends.
struct SpawnSetup {
  posix_spawnattr_t attr{};
  posix_spawn_file_actions_t actions{};
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// SIGPIPE blocked in this thread while it writes to the pipe: a reader that died gives EPIPE, and
// the signal it raised is taken back, so the process's own disposition is never changed.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() {
    if (raised_) {
      const timespec zero{0, 0};
      sigtimedwait(&pipe_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;
  void raised() { raised_ = true; }

 private:
  sigset_t pipe_{}, old_{};
  bool raised_ = false;
};

}  // namespace

std::string ExternalProgram::path() const {
  const char* given = env.empty() ? nullptr : std::getenv(env.c_str());
  return given != nullptr && *given != '\0' ? given : name;
}

ChildProcess::ChildProcess(const ExternalProgram& program, const std::vector<std::string>& args,
                           bool pipe_stdin, const std::string& working_dir)
    : name_(program.name) {
  const std::string path = program.path();
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  std::string log = (tmp / ("bimanip-" + program.name + "-XXXXXX")).string();
  const int log_fd = mkostemp(log.data(), O_CLOEXEC);
  if (log_fd < 0)
    throw std::runtime_error("cannot create a log file for " + program.name + " in " +
                             tmp.string() + ": " + std::strerror(errno));
  log_path_ = log;
  int in[2] = {-1, -1};
  if (pipe_stdin && pipe2(in, O_CLOEXEC) != 0) {
    close(log_fd);
    throw std::runtime_error("cannot make a pipe to " + program.name + ": " + std::strerror(errno));
  }
  SpawnSetup s;
  if (pipe_stdin)
    posix_spawn_file_actions_adddup2(&s.actions, in[0], 0);
  else
    posix_spawn_file_actions_addopen(&s.actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&s.actions, log_fd, 1);
  posix_spawn_file_actions_adddup2(&s.actions, log_fd, 2);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&s.actions, working_dir.c_str());
  // The child starts with SIGPIPE at its default and nothing blocked, whatever this process does.
  sigset_t none, pipe;
  sigemptyset(&none);
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  posix_spawnattr_setsigmask(&s.attr, &none);
  posix_spawnattr_setsigdefault(&s.attr, &pipe);
  posix_spawnattr_setflags(&s.attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<std::string> argv_text{path};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, path.c_str(), &s.actions, &s.attr, argv.data(), environ);
  close(log_fd);
  if (pipe_stdin) close(in[0]);
  if (rc != 0) {
    if (pipe_stdin) close(in[1]);
    pid_ = -1;
    std::filesystem::remove(log_path_);
    if (rc == ENOENT)
      throw std::runtime_error("'" + path + "' not found: install Debian's " + program.package +
                               " (scripts/setup does)" +
                               (program.env.empty() ? "" : " or set " + program.env));
    throw std::runtime_error("cannot start '" + path + "': " + std::strerror(rc));
  }
  if (pipe_stdin) {
    stdin_fd_ = in[1];
    // A frame of video in the pipe at once (64 KiB by default; best effort, the kernel caps it).
    fcntl(stdin_fd_, F_SETPIPE_SZ, 1 << 20);
  }
}

ChildProcess::~ChildProcess() {
  wait();
  std::error_code ec;
  std::filesystem::remove(log_path_, ec);
}

bool ChildProcess::write(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  SigpipeBlock block;
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (errno == EPIPE) block.raised();
      close(stdin_fd_);
      stdin_fd_ = -1;
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string ChildProcess::wait() {
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (waited_ || pid_ < 0) return ended_;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  waited_ = true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return ended_;
  ended_ = WIFEXITED(status) ? name_ + " exited with " + std::to_string(WEXITSTATUS(status))
                             : name_ + " was killed by signal " + std::to_string(WTERMSIG(status));
  const std::string said = file_tail(log_path_, 4);
  if (!said.empty()) ended_ += ": " + said;
  return ended_;
}

std::string file_tail(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last) out += (out.empty() ? "" : " | ") + l;
  return out;
}

}  // namespace bimanip::app
