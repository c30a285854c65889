#pragma once
// One stage of a run as its report keeps it, and the console line that announces it.

#include <string>

namespace bimanip::agents {

struct StageRecord {
  std::string name;
  double t_start_s = 0.0, t_end_s = 0.0;
  bool physical = false;  // ran on the cell with its sensors
  std::string detail;
};

// "[  12.345 s] localize   ...", "  (not physical)" appended when it was not.
std::string stage_line(const StageRecord& r);

}  // namespace bimanip::agents
