#include "bimanip/skill/library/cube_localizer.hpp"

#include <algorithm>
#include <stdexcept>

namespace bimanip::skill::library {

std::optional<CubeDetection> RedBlobLocalizer::locate(const effector::Image& image,
                                                      const effector::CameraInfo& camera) {
  if (image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument(
        "red-blob localizer: image size does not match its width and height");
  }
  double su = 0, sv = 0;
  long n = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const std::uint8_t* px = &image.rgb[(static_cast<std::size_t>(v) * image.width + u) * 3];
      if (px[0] > 150 && px[1] < 80 && px[2] < 80) {
        su += u;
        sv += v;
        ++n;
      }
    }
  }
  if (n < 20) return std::nullopt;
  const auto& K = camera.intrinsics;
  // The ray through the centroid, in the world, meets the top-face plane.
  const Eigen::Vector3d dir_cam((su / n - K.cx) / K.fx, (sv / n - K.cy) / K.fy, 1.0);
  const Eigen::Vector3d origin = camera.T_world_camera.translation();
  const Eigen::Vector3d dir = camera.T_world_camera.rotation() * dir_cam;
  if (std::abs(dir.z()) < 1e-9) return std::nullopt;
  const double s = (top_z_ - origin.z()) / dir.z();
  if (s <= 0) return std::nullopt;
  CubeDetection d;
  d.T_world_cube.translation() = origin + s * dir - Eigen::Vector3d(0, 0, 0.5 * size_);
  const double expected_px = std::pow(K.fx * size_ / s / dir.norm(), 2);
  d.confidence = std::clamp(static_cast<double>(n) / expected_px, 0.0, 1.0);
  return d;
}

}  // namespace bimanip::skill::library
