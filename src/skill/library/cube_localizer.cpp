#include "bimanip/skill/library/cube_localizer.hpp"

#include <algorithm>
#include <stdexcept>

namespace bimanip::skill::library {

std::optional<CubeDetection> RedBlobLocalizer::locate(
    const effector::Image& image, const effector::CameraInfo& camera,
    const std::optional<Eigen::Isometry3d>& /*expected*/) {
  if (image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument(
        "red-blob localizer: image size does not match its width and height");
  }
  double su = 0, sv = 0;
  long n = 0;
  bool clipped = false;  // the blob reaches the image's border: its size and centre are cut
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const std::uint8_t* px = &image.rgb[(static_cast<std::size_t>(v) * image.width + u) * 3];
      if (px[0] > 150 && px[1] < 80 && px[2] < 80) {
        su += u;
        sv += v;
        ++n;
        clipped = clipped || u == 0 || v == 0 || u == image.width - 1 || v == image.height - 1;
      }
    }
  }
  if (n < 20 || clipped) return std::nullopt;
  const auto& K = camera.intrinsics;
  const Eigen::Vector3d ray_cam((su / n - K.cx) / K.fx, (sv / n - K.cy) / K.fy, 1.0);
  const Eigen::Vector3d origin = camera.T_world_camera.translation();
  const Eigen::Vector3d ray = camera.T_world_camera.rotation() * ray_cam;
  // Looking down, the ray meets the top face's plane: exact. From the side that is ill-posed
  // (a grazing ray), and the square's size gives the depth instead: it is (2r + 1) pixels wide
  // for a half-width r = fx (size / 2) / z.
  double s = 0;
  if (std::abs(ray.normalized().z()) > 0.3) {
    s = (top_z_ - origin.z()) / ray.z();
  } else {
    const double r = 0.5 * (std::sqrt(static_cast<double>(n)) - 1.0);
    s = K.fx * 0.5 * size_ / r;
  }
  if (!(s > 0)) return std::nullopt;
  CubeDetection d;
  d.T_world_cube.translation() = origin + s * ray - Eigen::Vector3d(0, 0, 0.5 * size_);
  const double expected_px = std::pow(K.fx * size_ / s, 2);
  d.confidence = std::clamp(static_cast<double>(n) / expected_px, 0.0, 1.0);
  return d;
}

}  // namespace bimanip::skill::library
