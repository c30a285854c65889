#include "app/sim_config_loading.hpp"

namespace bimanip::app {

sim::SimConfig load_sim_config_with_faults(const std::string& config_path,
                                           const std::string& faults_path) {
  sim::SimConfig c = config_path.empty() ? sim::SimConfig{} : sim::load_sim_config(config_path);
  if (!faults_path.empty()) {
    const sim::SimConfig f = sim::load_sim_config(faults_path);
    c.faults = f.faults;
    c.cube.jam_probability = f.cube.jam_probability;
  }
  return c;
}

}  // namespace bimanip::app
