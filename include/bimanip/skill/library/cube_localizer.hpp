#pragma once
// What the skills ask of vision: find the cube in a camera image and give its pose, optionally
// near where it is expected (a hand's kinematics say where the cube is: Reach's look before the
// approach). RedBlobLocalizer is the minimal one for the test plant's synthetic images (a red
// square seen from above); `bimanip run` gives the skills one on vision::localize_cube (vision/
// does not depend on skills: the adapter lives in app/, StickerGridLocalizer).

#include <optional>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::skill::library {

struct CubeDetection {
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
  double confidence = 0.0;  // 0..1
};

class CubeLocalizer {
 public:
  virtual ~CubeLocalizer() = default;
  // `expected`: the cube's expected world pose, or nullopt (anywhere in view).
  virtual std::optional<CubeDetection> locate(
      const effector::Image& image, const effector::CameraInfo& camera,
      const std::optional<Eigen::Isometry3d>& expected) = 0;
};

// The plant's synthetic images draw the cube's top face as a red square facing the camera, of the
// face's apparent size. The ray through its centroid meets the top face's plane (z =
// top_height_m) when the camera looks down; from the side, the square's size gives the depth
// along it. The cube is upright (orientation: the world's). Confidence: the blob's area against
// the area a cube at that distance would cover; a blob cut by the image's border is no
// detection. It ignores `expected` (one blob, one answer).
class RedBlobLocalizer final : public CubeLocalizer {
 public:
  RedBlobLocalizer(double top_height_m, double cube_size_m)
      : top_z_(top_height_m), size_(cube_size_m) {}
  std::optional<CubeDetection> locate(const effector::Image& image,
                                      const effector::CameraInfo& camera,
                                      const std::optional<Eigen::Isometry3d>& expected) override;

 private:
  double top_z_;
  double size_;
};

}  // namespace bimanip::skill::library
