// Kinematics benchmark (closed-form and numerical IK vs Orocos KDL, grasp feasibility).
// Usage: bench_kinematics [--poses N] [--seed S] [--guess-noise RAD] [--config FILE]; prints one
// JSON object. Same code as `bimanip bench kinematics --json`.

#include <cstdlib>
#include <iostream>
#include <string>

#include "bimanip/robot/cell_loader.hpp"
#include "kinematics_benchmark.hpp"

int main(int argc, char** argv) {
  bimanip::bench::KinematicsBenchOptions options;
  std::string config = bimanip::robot::default_cell_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--poses") {
      options.poses = std::atoi(argv[i + 1]);
    } else if (flag == "--seed") {
      options.seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (flag == "--guess-noise") {
      options.guess_noise_rad = std::atof(argv[i + 1]);
    } else if (flag == "--config") {
      config = argv[i + 1];
    } else {
      std::cerr << "error: unknown option " << flag << '\n';
      return 1;
    }
  }
  try {
    const auto result =
        bimanip::bench::run_kinematics_bench(bimanip::robot::load_cell_model(config), options);
    std::cout << bimanip::bench::to_json(result).dump(2) << '\n';
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
