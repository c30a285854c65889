#pragma once
// MuJoCo renders of the simulated cell for the vision tests: the cube placed at a given pose
// (no physics step, so it stays there), scrambled, seen by the global camera.

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::vision::test {

struct SimView {
  effector::Image image;
  effector::CameraInfo camera;
  sim::CubeTruth truth;
};

inline std::vector<cube::FaceTurn> random_turns(std::mt19937_64& rng, int count = 25) {
  std::uniform_int_distribution<int> face(0, 5), turns(1, 3);
  std::vector<cube::FaceTurn> out;
  for (int i = 0; i < count; ++i)
    out.push_back({static_cast<cube::Face>(face(rng)), static_cast<std::uint8_t>(turns(rng))});
  return out;
}

inline const robot::CellModel& cell_model() {
  static const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  return model;
}

// The cube's home position turned by R (cube frame axes in the world).
inline Eigen::Isometry3d cube_at_home(const Eigen::Matrix3d& R,
                                      const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = cell_model().T_world_cube_home;
  T.linear() = R;
  T.translation() += offset;
  return T;
}

inline SimView render_sim_view(const Eigen::Isometry3d& T_world_cube,
                               const std::vector<cube::FaceTurn>& scramble,
                               const sim::CameraFault& fault = {}, std::uint64_t seed = 1) {
  sim::SimConfig config;
  config.seed = seed;
  config.cube.T_world_cube = T_world_cube;
  config.cube.on_pedestal = false;
  config.faults.camera = fault;
  sim::SimCell cell(cell_model(), config);
  cell.scramble(scramble);
  SimView v;
  v.image = cell.capture("global", &v.camera);
  v.truth = cell.cube_truth();
  return v;
}

}  // namespace bimanip::vision::test
