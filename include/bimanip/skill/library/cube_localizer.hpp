#pragma once
// What the Localize skill asks of vision: find the cube in a camera image and give its pose.
// The one implementation is RedBlobLocalizer, the minimal one for the test plant's synthetic
// images (a red square seen from above). vision/ does not implement this interface:
// `bimanip run` localizes through the VSP's vision job (agents::VisionJob calling
// vision::localize_cube on the MuJoCo renders), not through the Localize skill.

#include <optional>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::skills {

struct CubeDetection {
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
  double confidence = 0.0;  // 0..1
};

class CubeLocalizer {
 public:
  virtual ~CubeLocalizer() = default;
  virtual std::optional<CubeDetection> locate(const effector::Image& image,
                                              const effector::CameraInfo& camera) = 0;
};

// Centroid of the red pixels, back-projected onto the horizontal plane of the cube's top face
// (z = top_height_m); orientation assumed aligned with the world. Confidence: the blob's area
// against the area a cube of that size would cover.
class RedBlobLocalizer final : public CubeLocalizer {
 public:
  RedBlobLocalizer(double top_height_m, double cube_size_m)
      : top_z_(top_height_m), size_(cube_size_m) {}
  std::optional<CubeDetection> locate(const effector::Image& image,
                                      const effector::CameraInfo& camera) override;

 private:
  double top_z_;
  double size_;
};

}  // namespace bimanip::skills
