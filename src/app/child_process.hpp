#pragma once
// A program of the machine run as a child process (ffmpeg for the run's video, gnuplot for the
// plots): its standard input a pipe from this process or /dev/null, its output and errors kept in
// a temporary file so that a failure can be reported with what the program said.

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bimanip::app {

// Which program: `env` names it when set (BIMANIP_FFMPEG=/opt/ffmpeg/bin/ffmpeg), else `name` on
// PATH; `package` is the Debian package to name when it is missing.
struct ExternalProgram {
  std::string name, env, package;
  [[nodiscard]] std::string path() const;
};

class ChildProcess {
 public:
  // Starts `program` with `args`, in `working_dir` if not empty. Throws std::runtime_error:
  // "'ffmpeg' not found: install Debian's ffmpeg (scripts/setup does) or set BIMANIP_FFMPEG", or
  // why it could not start.
  ChildProcess(const ExternalProgram& program, const std::vector<std::string>& args,
               bool pipe_stdin, const std::string& working_dir = {});
  // Closes its input and waits for it: a child never outlives its owner unreaped.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of `data` to its input (blocking while the pipe is full); false once the program
  // has closed its end (it exited or failed), without raising SIGPIPE in this process.
  bool write(const void* data, std::size_t size);
  // Closes its input and waits; empty if it exited 0, else how it ended ("exited with 1",
  // "killed by signal 9") and the last lines it printed.
  std::string wait();

 private:
  std::string name_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  std::string log_path_;
  std::string ended_;  // wait()'s answer, kept for a second call
  bool waited_ = false;
};

// The last `lines` lines of a text file, joined by " | " (for one-line error messages).
std::string file_tail(const std::string& path, std::size_t lines);

}  // namespace bimanip::app
