#pragma once
// A seeded start pose of the cube lying on the table: `bimanip run --cube-pose random`.

#include <Eigen/Geometry>
#include <cstdint>

#include "bimanip/sim/obstacle_box.hpp"

namespace bimanip::sim {

// Where on the table the random pose lies: two 30 x 20 cm areas, one in front of each arm, the
// centre at x = +-0.35 m, y 0. Each arm reaches all of its own from above at any yaw (its reach
// from above is x 0.1..0.6 m from the middle), and its eye camera a view of two faces or more
// (nearer its column than 0.55 m, only views from high above, which show one face); neither arm
// reaches the other's area, nor the middle.
struct TableArea {
  double centre_x_m = 0.35;  // either side: -x for arm1's, +x for arm2's
  double half_x_m = 0.15, half_y_m = 0.10;
};

// The cube resting on `table` (an edge of `cube_size_m`): in either area (a fair coin), uniform
// in it, on any of its six faces, any yaw: any of the 24 orientations, turned anyhow about the
// vertical. The same seed gives the same pose.
Eigen::Isometry3d random_table_pose(std::uint64_t seed, const ObstacleBox& table,
                                    double cube_size_m, const TableArea& area = {});

}  // namespace bimanip::sim
