#pragma once
// All 54 sticker colours of a cube from several camera views whose cube pose is known (from
// Localize or from the grasp): each view is sampled (sticker_sampler.hpp), the merge keeps each
// facelet's best sample and resolves the 54 under the cube's constraints.

#include <Eigen/Geometry>
#include <span>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/vision/sticker_sampler.hpp"

namespace bimanip::vision {

struct PosedView {
  effector::Image image;
  effector::CameraInfo camera;
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();  // the cube's pose at the shot
  std::vector<OccluderBox> occluders;                              // e.g. the jaws holding it
};

struct PosedViewsOptions {
  SamplerOptions sampler;  // its occluders are added to every view's own
  MergeOptions merge;
};

// The resolver's verdict on all 54 stickers of the cube `geometry` (check reading.status: ok,
// ambiguous or impossible) with the sample used for each facelet. Throws std::invalid_argument for
// no views or a view whose image does not match its camera, std::runtime_error naming the facelets
// (U1..B9) no view saw.
MergedColours read_posed_views(std::span<const PosedView> views, const CubeGeometry& geometry,
                               const PosedViewsOptions& options = {});

}  // namespace bimanip::vision
