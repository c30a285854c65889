#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "bimanip/common/clock.hpp"

namespace bimanip::common {
namespace {

// Spins (CPU time, not sleep) until the thread has used `ms` of CPU.
void burn_cpu_ms(double ms) {
  const double start = thread_cpu_ms();
  volatile double x = 0;
  while (thread_cpu_ms() - start < ms) x = x + 1;
}

TEST(Clock, WallTimeAdvancesWhileSleepingAndCpuTimeDoesNot) {
  const double wall0 = wall_ms(), cpu0 = thread_cpu_ms();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_GE(wall_ms() - wall0, 20.0);
  EXPECT_LT(thread_cpu_ms() - cpu0, 15.0);  // sleeping uses (almost) no CPU
}

TEST(Clock, ProcessCpuCountsTheThreadsCpu) {
  const double thread0 = thread_cpu_ms(), process0 = process_cpu_ms();
  burn_cpu_ms(10);
  EXPECT_GE(thread_cpu_ms() - thread0, 10.0);
  EXPECT_GE(process_cpu_ms() - process0, 10.0);
}

TEST(Clock, SecondsAreMilliseconds) {
  const double ms = thread_cpu_ms();
  const double s = thread_cpu_s();
  EXPECT_GE(s * 1e3, ms);
  EXPECT_LT(s * 1e3 - ms, 50.0);
  EXPECT_GT(process_cpu_s(), 0.0);
}

}  // namespace
}  // namespace bimanip::common
