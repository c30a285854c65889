#pragma once
// A fixed box in the cell (a fixture, a bin, a wall): part of the cell as the controller knows it
// (its planning scene avoids it) and of the simulated world (the cube and the jaws collide with
// it; the arms' links collide with nothing in the simulation).

#include <Eigen/Geometry>
#include <string>

namespace bimanip::sim {

struct ObstacleBox {
  std::string name;
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

}  // namespace bimanip::sim
