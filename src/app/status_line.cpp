#include "app/status_line.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <ostream>

namespace bimanip::app {
namespace {

constexpr const char* kEraseLine = "\r\033[K";

// The width of the terminal on stdout or stderr, whichever answers (0 if neither).
int terminal_width() {
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    winsize w{};
    if (ioctl(fd, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  }
  return 0;
}

}  // namespace

void StatusLine::print(const std::string& line) {
  const bool redraw = shown_;
  clear();
  out_ << line << '\n';
  if (redraw) {
    out_ << last_;
    shown_ = true;
  }
  out_ << std::flush;
}

void StatusLine::show(const std::string& status) {
  if (!terminal_) return;
  last_ = status;
  const int width = terminal_width();
  if (width > 1 && last_.size() >= static_cast<std::size_t>(width)) last_.resize(width - 1);
  out_ << kEraseLine << last_ << std::flush;
  shown_ = true;
}

void StatusLine::clear() {
  if (!shown_) return;
  out_ << kEraseLine << std::flush;
  shown_ = false;
}

}  // namespace bimanip::app
