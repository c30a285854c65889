#pragma once
// The clocks that budgets and figures read, in one place below every layer. Wall time is the
// steady clock (monotonic: a budget never jumps with the time of day). CPU time is the fair
// measure of a computation on a shared machine: it does not count other processes' turns on
// the cores.

namespace bimanip::common {

// Steady-clock time in ms (an arbitrary epoch: compare two readings).
[[nodiscard]] double wall_ms();
// CPU time of the calling thread, in ms.
[[nodiscard]] double thread_cpu_ms();
// CPU time of the whole process (all its threads), in ms.
[[nodiscard]] double process_cpu_ms();

[[nodiscard]] inline double thread_cpu_s() { return 1e-3 * thread_cpu_ms(); }
[[nodiscard]] inline double process_cpu_s() { return 1e-3 * process_cpu_ms(); }

}  // namespace bimanip::common
