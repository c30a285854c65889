#pragma once
// The sim config of a command's --config and --faults options, read the same way by every
// simulated-cell command.

#include <string>

#include "bimanip/sim/sim_config.hpp"

namespace bimanip::app {

// The config in `config_path` (nominal when empty). A non-empty `faults_path` is a second sim
// config laid over the first key by key (sim::parse_sim_config): what it names replaces the
// config's value, what it does not name stays, so that one fault file applies to any config.
sim::SimConfig load_sim_config_with_faults(const std::string& config_path,
                                           const std::string& faults_path = {});

}  // namespace bimanip::app
