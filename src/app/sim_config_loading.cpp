#include "app/sim_config_loading.hpp"

#include <array>
#include <sstream>
#include <stdexcept>

#include "bimanip/robot/pose.hpp"
#include "bimanip/sim/table_pose.hpp"

namespace bimanip::app {

sim::SimConfig load_sim_config_with_faults(const std::string& config_path,
                                           const std::string& faults_path) {
  const sim::SimConfig c =
      config_path.empty() ? sim::SimConfig{} : sim::load_sim_config(config_path);
  return faults_path.empty() ? c : sim::load_sim_config(faults_path, c);
}

void set_cube_pose(sim::SimConfig& config, const std::string& cube_pose, std::uint64_t seed,
                   double cube_size_m) {
  if (cube_pose.empty()) return;
  if (cube_pose == "post") {
    config.cube.on_table = false;
    config.cube.T_world_cube.reset();
    return;
  }
  if (!config.table) config.table = sim::default_table();
  const double size = cube_size_m + config.cube.size_error_m;
  config.cube.on_table = true;
  if (cube_pose == "random") {
    config.cube.T_world_cube = sim::random_table_pose(seed, *config.table, size);
    return;
  }
  std::istringstream in(cube_pose);
  std::array<double, 6> v{};
  for (double& x : v)
    if (!(in >> x))
      throw std::invalid_argument(
          "--cube-pose: expected post, random or 6 numbers \"x y z roll "
          "pitch yaw\" (m, rad), got '" +
          cube_pose + "'");
  std::string rest;
  if (in >> rest)
    throw std::invalid_argument("--cube-pose: more than 6 numbers in '" + cube_pose + "'");
  const Eigen::Isometry3d T = robot::pose_from_xyz_rpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
  sim::check_rests_on_table(T, *config.table, size, "--cube-pose");
  config.cube.T_world_cube = T;
}

}  // namespace bimanip::app
