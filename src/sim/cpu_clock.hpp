#pragma once
// CPU time of the calling thread: throughput figures that do not depend on what else the
// machine runs (wall-clock time would count other processes' turns on the cores).

#include "bimanip/cube/search_budget.hpp"

namespace bimanip::sim {

inline double thread_cpu_seconds() { return 1e-3 * cube::thread_cpu_ms(); }

}  // namespace bimanip::sim
