#pragma once
// The sim config of a command's --config and --faults options, read the same way by every
// simulated-cell command.

#include <cstdint>
#include <string>

#include "bimanip/sim/sim_config.hpp"

namespace bimanip::app {

// The config in `config_path` (nominal when empty). A non-empty `faults_path` is a second sim
// config laid over the first key by key (sim::parse_sim_config): what it names replaces the
// config's value, what it does not name stays, so that one fault file applies to any config.
sim::SimConfig load_sim_config_with_faults(const std::string& config_path,
                                           const std::string& faults_path = {});

// `bimanip run --cube-pose`: "post" (standing on its post at the handling pose), "random" (lying
// on the table at the seed's pose, sim::random_table_pose) or "x y z roll pitch yaw" (m, rad;
// lying on the table). Adds the default table where the config has none. Throws
// std::invalid_argument naming --cube-pose and what is wrong.
void set_cube_pose(sim::SimConfig& config, const std::string& cube_pose, std::uint64_t seed,
                   double cube_size_m);

}  // namespace bimanip::app
