// The planner benchmark as a stand-alone program: bench_plan [states] [seed] [alternatives].
// Same figures as `bimanip bench plan --json` (one implementation: task/plan_benchmark).

#include <cstdlib>
#include <iostream>

#include "bimanip/task/plan_benchmark.hpp"

int main(int argc, char** argv) {
  bimanip::task::PlanBenchOptions options;
  if (argc > 1) options.states = std::atoi(argv[1]);
  if (argc > 2) options.seed = std::strtoull(argv[2], nullptr, 10);
  if (argc > 3) options.alternatives = std::atoi(argv[3]);
  if (options.states < 1 || options.alternatives < 1) {
    std::cerr << "usage: bench_plan [states >= 1] [seed] [alternatives >= 1]\n";
    return 2;
  }
  const auto setup = bimanip::task::PlannerSetup::load();
  std::cout << bimanip::task::run_plan_benchmark(*setup, options).dump(2) << '\n';
  return 0;
}
