#pragma once
// The faults of a campaign run, drawn from a seed: one fault class per run, written as a faults
// file (YAML, laid over the run's config with `bimanip run --faults`), so that the file alone
// reproduces the run's world. Calibration errors are drawn at their class's bound in a random
// direction (the worst case of "up to"); scale factors uniformly over their range.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace bimanip::sim {

enum class FaultClass {
  None,         // the nominal cell
  BaseError,    // one arm's base off by 2 mm and 0.5 deg
  HandEye,      // one eye camera's mount off by 1 mm and 0.3 deg
  ForceTorque,  // F/T bias and noise on both wrists
  Camera,       // pixel noise (std 0 to 8) and light (x0.5 to x1.3)
  JawFriction,  // jaw pad friction x0.5 to x1.5
  CubeMechanics,  // the cube's edge +-0.5 mm, its layers' friction, detent and break-away
  Jams,           // every turn start jams with probability 0.3
  CubePose,       // the cube 5 mm and 3 deg off its handling pose on the post
};

[[nodiscard]] std::span<const FaultClass> all_fault_classes();
[[nodiscard]] std::string_view name(FaultClass c);
// Throws std::invalid_argument naming the unknown class and the known ones.
[[nodiscard]] FaultClass parse_fault_class(std::string_view text);

// The faults file of one run of class `c`. `T_world_cube_home` is the model's handling pose
// (the CubePose class moves the cube from it).
[[nodiscard]] std::string draw_faults(FaultClass c, std::uint64_t seed,
                                      const Eigen::Isometry3d& T_world_cube_home);

}  // namespace bimanip::sim
