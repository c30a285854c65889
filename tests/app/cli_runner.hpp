#pragma once
// Runs the built `bimanip` command in a shell and captures what it prints, for end-to-end tests.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace bimanip::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr, merged
};

inline CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(BIMANIP_CLI) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace bimanip::test
