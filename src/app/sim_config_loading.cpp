#include "app/sim_config_loading.hpp"

namespace bimanip::app {

sim::SimConfig load_sim_config_with_faults(const std::string& config_path,
                                           const std::string& faults_path) {
  const sim::SimConfig c =
      config_path.empty() ? sim::SimConfig{} : sim::load_sim_config(config_path);
  return faults_path.empty() ? c : sim::load_sim_config(faults_path, c);
}

}  // namespace bimanip::app
