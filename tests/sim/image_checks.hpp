#pragma once
// Pixel helpers for the sim tests' images: where a world point lands, and sticker colours.

#include <Eigen/Geometry>
#include <optional>

#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::sim::test {

// The pixel (u, v) a world point projects to through the camera's pose and intrinsics (OpenCV's
// pinhole convention); nothing if it is behind the camera.
inline std::optional<Eigen::Vector2d> project(const effector::CameraInfo& info,
                                              const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = info.T_world_camera.inverse() * p_world;
  if (p.z() <= 0.0) return std::nullopt;
  return Eigen::Vector2d(info.intrinsics.fx * p.x() / p.z() + info.intrinsics.cx,
                         info.intrinsics.fy * p.y() / p.z() + info.intrinsics.cy);
}

// Near a saturated sticker colour, any brightness.
inline bool red(int r, int g, int b) { return r > 100 && g < r / 3 && b < r / 3; }
inline bool green(int r, int g, int b) { return g > 80 && r < g / 2 && b < g / 2; }

}  // namespace bimanip::sim::test
