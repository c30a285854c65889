#pragma once
// Shared fixtures of the robot/ tests: the repository's cell and seeded random joint vectors.

#include <random>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::robot::test {

inline const CellModel& repo_cell() {
  static const CellModel cell =
      load_cell_model(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml");
  return cell;
}

inline JointVector random_within_limits(const ArmModel& arm, std::mt19937_64& rng) {
  JointVector q;
  for (int i = 0; i < 6; ++i) {
    std::uniform_real_distribution<double> u(arm.joints[std::size_t(i)].lower_rad,
                                             arm.joints[std::size_t(i)].upper_rad);
    q[i] = u(rng);
  }
  return q;
}

}  // namespace bimanip::robot::test
