#pragma once
// One status line on a terminal, rewritten in place under the lines a command prints (a run's
// progress, a campaign's). On anything else (a log file, a pipe) it shows nothing: the caller
// prints plain lines there at its own, modest rate.

#include <iosfwd>
#include <string>

namespace bimanip::app {

class StatusLine {
 public:
  StatusLine(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}
  ~StatusLine() { clear(); }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  [[nodiscard]] bool terminal() const { return terminal_; }
  // A line of the command's own output, above the status line (which is drawn again under it).
  void print(const std::string& line);
  // Replaces the status line (on a terminal only), cut to the terminal's width: a wrapped line
  // would be rewritten only in its last part.
  void show(const std::string& status);
  // Removes the status line (before a command's closing lines).
  void clear();

 private:
  std::ostream& out_;
  bool terminal_;
  bool shown_ = false;
  std::string last_;
};

}  // namespace bimanip::app
