#pragma once
// Grid geometry of the 3x3x3 cube shared by the MJCF generator and the cube mechanism.

#include <Eigen/Core>
#include <vector>

namespace bimanip::sim {

// The 26 visible cubies' grid positions in {-1,0,1}^3, in a fixed order (index = geom number).
inline const std::vector<Eigen::Vector3i>& cubie_grid() {
  static const std::vector<Eigen::Vector3i> grid = [] {
    std::vector<Eigen::Vector3i> g;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x != 0 || y != 0 || z != 0) g.emplace_back(x, y, z);
    return g;
  }();
  return grid;
}

// Which grid axis (0 x, 1 y, 2 z) a face's normal lies on.
inline int axis_of(const Eigen::Vector3i& normal) {
  return normal.x() != 0 ? 0 : (normal.y() != 0 ? 1 : 2);
}

}  // namespace bimanip::sim
