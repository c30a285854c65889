#include "app/sticker_grid_localizer.hpp"

#include "bimanip/vision/image_conversion.hpp"

namespace bimanip::app {

std::optional<skill::library::CubeDetection> StickerGridLocalizer::locate(
    const effector::Image& image, const effector::CameraInfo& camera,
    const std::optional<Eigen::Isometry3d>& expected) {
  vision::LocalizeOptions o = options_;
  o.expected_T_world_cube = expected;
  const vision::CubePose p = vision::localize_cube(vision::to_bgr(image), camera, cube_, o);
  if (!p.found) return std::nullopt;
  return skill::library::CubeDetection{p.T_world_cube, p.confidence};
}

}  // namespace bimanip::app
