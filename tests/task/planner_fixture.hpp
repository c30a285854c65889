#pragma once
// A planning cell on the toy arms, and seeded random face-turn sequences, shared by the tests.

#include <random>
#include <vector>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/planning_cell.hpp"
#include "toy_arm_oracle.hpp"

namespace bimanip::test {

// The toy arms hold the repository cell's cube with its jaws (config/cell.yaml).
inline robot::GraspGeometry repo_grasp_geometry() {
  static const robot::GraspGeometry g(
      robot::load_cell_model(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml"));
  return g;
}

inline task::PlanningCell toy_cell(const ToyArmOracle& oracle) {
  task::CellLayout layout{.geometry = repo_grasp_geometry()};
  layout.cube_sites = {task::CubeSite{}};
  return task::PlanningCell(oracle, task::MotionTimeModel(toy_arm_models(), {}), layout);
}

// A random sequence with no two consecutive turns of the same face (as solvers emit).
inline std::vector<cube::FaceTurn> random_turns(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<cube::FaceTurn> out;
  while (static_cast<int>(out.size()) < n) {
    const auto face = static_cast<cube::Face>(rng() % 6);
    if (!out.empty() && out.back().face == face) continue;
    out.push_back({face, static_cast<std::uint8_t>(rng() % 3 + 1)});
  }
  return out;
}

}  // namespace bimanip::test
