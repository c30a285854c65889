// bench_solver: the solver figures of issue 2 as a stand-alone program (the same measurement
// as `bimanip bench solver --json`; see bimanip/cube/solver_benchmark.hpp).
// Usage: bench_solver [STATES [BUDGETS_MS,... [wall|cpu]]]  (cpu: budgets in thread CPU time)

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "bimanip/cube/solver_benchmark.hpp"

int main(int argc, char** argv) {
  bimanip::cube::SolverBenchmarkConfig config;
  if (argc > 1) config.states = std::atoi(argv[1]);
  if (argc > 2) {
    config.budgets_ms.clear();
    std::stringstream in(argv[2]);
    for (std::string item; std::getline(in, item, ',');)
      config.budgets_ms.push_back(std::stod(item));
  }
  if (argc > 3) {
    const std::string clock = argv[3];
    if (clock != "wall" && clock != "cpu") {
      std::cerr << "bench_solver: the budget clock must be 'wall' or 'cpu', got '" << clock
                << "'\n";
      return 2;
    }
    config.cpu_budget = clock == "cpu";
  }
  if (config.states < 1) {
    std::cerr << "bench_solver: STATES must be a positive integer\n";
    return 2;
  }
  const auto result = bimanip::cube::run_solver_benchmark(config);
  std::cout << bimanip::cube::to_json(config, result).dump(2) << '\n';
  return 0;
}
