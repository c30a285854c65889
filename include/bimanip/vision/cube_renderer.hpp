#pragma once
// A small pinhole renderer of the cube for tests and benchmarks, without the simulated cell:
// a black body with coloured stickers (gapped), Lambertian shading, a colour cast,
// background clutter, an occluding gripper-like shape, glare, blur and sensor noise. Visible
// faces are drawn as projected convex polygons (a convex body needs no depth sort); clutter
// behind, occluder in front (painter's order).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/vision/colour_scheme.hpp"
#include "bimanip/vision/cube_geometry.hpp"

namespace bimanip::vision {

struct RenderOptions {
  std::uint64_t seed = 0;
  double ambient = 0.35, diffuse = 0.75;
  Eigen::Vector3d light_from_camera{0.3, -0.6, -1.0};  // direction toward the light, camera frame
  std::array<double, 3> cast{1.0, 1.0, 1.0};           // per-channel gains (R, G, B), linear light
  double noise_sigma = 2.0;                            // 8-bit levels
  double blur_sigma = 0.6;                             // pixels, 0 for none
  int clutter = 6;                                     // background shapes
  bool gripper = false;  // a finger-like shape partly covering the cube
  bool glare = false;    // a specular spot on one sticker
  // Draws a random, plausible set of the above (seeded).
  static RenderOptions random(std::uint64_t seed);
};

// A scene describes its cube, size included (there is no default): CubeScene{.geometry = ...}.
struct CubeScene {
  std::array<int, 54> facelet_faces{};  // the face colour (URFDLB index) each facelet shows
  Eigen::Isometry3d T_camera_cube = Eigen::Isometry3d::Identity();
  effector::CameraIntrinsics intrinsics{};
  ColourScheme scheme{};
  CubeGeometry geometry;
};

// BGR, CV_8UC3, intrinsics.width x intrinsics.height.
cv::Mat render_cube(const CubeScene& scene, const RenderOptions& options);

// Faces whose outside the camera sees (at a grazing angle below min_cos they count as unseen).
std::vector<cube::Face> visible_faces(const Eigen::Isometry3d& T_camera_cube, const CubeGeometry& g,
                                      double min_cos = 0.0);

}  // namespace bimanip::vision
