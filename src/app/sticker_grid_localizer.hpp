#pragma once
// The skills' cube localizer on real vision: vision::localize_cube (sticker grids, PnP) behind
// skill::library::CubeLocalizer, for Reach's look before an approach. An expected pose (where
// the hand's kinematics put the cube) picks among the poses one face leaves open.

#include "bimanip/skill/library/cube_localizer.hpp"
#include "bimanip/vision/cube_geometry.hpp"
#include "bimanip/vision/cube_localizer.hpp"

namespace bimanip::app {

class StickerGridLocalizer final : public skill::library::CubeLocalizer {
 public:
  StickerGridLocalizer(vision::CubeGeometry cube, vision::LocalizeOptions options)
      : cube_(cube), options_(std::move(options)) {}
  std::optional<skill::library::CubeDetection> locate(
      const effector::Image& image, const effector::CameraInfo& camera,
      const std::optional<Eigen::Isometry3d>& expected) override;

 private:
  vision::CubeGeometry cube_;
  vision::LocalizeOptions options_;
};

}  // namespace bimanip::app
