#pragma once
// CPU time of the calling thread: throughput figures that do not depend on what else the
// machine runs (wall-clock time would count other processes' turns on the cores).

#include <ctime>

namespace bimanip::sim {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace bimanip::sim
