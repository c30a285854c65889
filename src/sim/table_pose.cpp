#include "bimanip/sim/table_pose.hpp"

#include <array>
#include <cmath>
#include <random>

#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {

Eigen::Isometry3d random_table_pose(std::uint64_t seed, const ObstacleBox& table,
                                    double cube_size_m, const TableArea& area) {
  std::mt19937_64 rng(seed * 7 + 5);  // apart from the faults' and the cell's streams
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
  const double x = side * area.centre_x_m + area.half_x_m * (2 * unit(rng) - 1);
  const double y = area.half_y_m * (2 * unit(rng) - 1);
  // The face down: +z's (none), then the four side faces and -z.
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const std::array<Eigen::Matrix3d, 6> down{
      Eigen::Matrix3d::Identity(),
      AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix(),
      AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix(),
      AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(),
      AngleAxisd(-M_PI / 2, Vector3d::UnitY()).toRotationMatrix(),
      AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix()};
  const auto face = static_cast<std::size_t>(std::min(5.0, std::floor(6 * unit(rng))));
  const double yaw = 2 * M_PI * unit(rng);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix() * down[face];
  const Eigen::Vector3d c = table.T_world_box.translation();
  T.translation() = Eigen::Vector3d(c.x() + x, c.y() + y, resting_height(table, cube_size_m));
  return T;
}

}  // namespace bimanip::sim
