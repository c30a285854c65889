#pragma once
// Sticker colours from images of a cube whose pose is (roughly) known, and all 54 resolved from
// several such views: the cube is held up to a camera in a few orientations, each image gives the
// stickers it shows, the merge keeps each facelet's best sample and resolves them together.
//
// Each sticker's inner patch (half its side, so a pose off by a few millimetres still samples
// inside it) is projected into the image; the patch colour is a trimmed mean about its CIELAB
// median. A sample is trusted only if the face is seen squarely enough, the patch is large enough
// and uniform, and the body gap around the sticker is darker than the sticker: a jaw, a finger or
// anything else covering a sticker fails at least one of these (a grey jaw fully covering a
// sticker is uniform, but has no dark gap around it).

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/cube_geometry.hpp"

namespace bimanip::vision {

enum class StickerVisibility {
  Seen,        // sampled and trusted
  BackFacing,  // its face turns away from the camera
  Oblique,     // seen too obliquely or too small to sample
  OutOfImage,  // (part of) its patch falls outside the image or behind the camera
  Occluded,    // something covers it: patch not uniform or no dark gap around it
};
const char* to_string(StickerVisibility v);

struct StickerSample {
  StickerVisibility visibility = StickerVisibility::BackFacing;
  double confidence = 0;        // 0..1; 0 unless Seen
  StickerRgb rgb{};             // trimmed-mean sRGB of the inner patch (also when not trusted)
  std::array<double, 3> lab{};  // the same in CIELAB (L* 0..100)
  double cos_view = 0;          // cosine between the face normal and the direction to the camera
  double patch_px = 0;          // shorter side of the projected inner patch (pixels)
  double uniformity = 0;        // fraction of patch pixels within max_patch_delta_e of its median
  double gap_contrast = 0;      // patch brightness / brightness of the body gap around it
  [[nodiscard]] bool seen() const { return visibility == StickerVisibility::Seen; }
};

// Facelet order URFDLB, each face row-major as in the net (cube_geometry.hpp).
using StickerSamples = std::array<StickerSample, 54>;

// A box known to stand in the scene (a gripper jaw from the arm's kinematics), in the world frame.
struct OccluderBox {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // m, along the box's own axes
};

struct SamplerOptions {
  // Stickers whose patch a known box hides from the camera (a ray from the camera to its centre
  // or a corner passes through the box) are Occluded whatever the image shows: the reliable
  // check for a jaw covering whole stickers of a far-away cube.
  std::vector<OccluderBox> occluders;
  double patch_fraction = 0.5;    // inner patch side / sticker side
  double min_cos_view = 0.3;      // steeper than ~73° from the normal: oblique
  double min_patch_px = 2.5;      // a patch narrower than this in the image: oblique
  double max_patch_delta_e = 12;  // CIELAB distance of a pixel that still counts as the patch's
  double min_uniformity = 0.9;
  // Uniformity is measured on the image smoothed by a Gaussian of this sigma (pixels; 0: not
  // smoothed): sensor noise of 8 grey levels on a dim image scatters a patch's pixels past
  // max_patch_delta_e, while a cover's edge stays an edge. The colour is the raw pixels'.
  double uniformity_smoothing_px = 1.0;
  // The patch must be this much brighter (max of R, G, B) than the body gap around the sticker;
  // checked only where the gap is at least min_gap_px wide in the image (else it is unresolved).
  // (A gap under ~2.5 px comes and goes with rasterization and blur, so far-away cubes are checked
  // for uniformity only: a cover of a whole sticker and its gaps goes unseen there.)
  double min_gap_contrast = 2.5;
  double min_gap_px = 2.5;
};

// Samples every sticker of the cube (`geometry`, at T_world_cube) the camera can see. `bgr` is the
// camera's image (CV_8UC3, the size of its intrinsics; throws std::invalid_argument otherwise, or
// for a non-finite pose).
StickerSamples sample_stickers(const cv::Mat& bgr, const effector::CameraInfo& camera,
                               const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                               const SamplerOptions& options = {});
StickerSamples sample_stickers(const effector::Image& image, const effector::CameraInfo& camera,
                               const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                               const SamplerOptions& options = {});

// Draws each sampled patch's outline on a copy: green seen, red occluded, yellow oblique.
cv::Mat draw_sticker_samples(const cv::Mat& bgr, const effector::CameraInfo& camera,
                             const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                             const StickerSamples& samples, const SamplerOptions& options = {});

struct MergeOptions {
  ResolverOptions resolver;
  // Facelets allowed to be never seen (then read from the cube's constraints alone); more
  // unseen ones than this is an error.
  int max_unseen = 0;
};

struct MergedColours {
  ColourReading reading;       // the resolver's verdict: check reading.status
  CubeColours rgb{};           // the sample used for each facelet
  StickerWeights weights{};    // its confidence (0: never seen)
  std::array<int, 54> view{};  // index of the view it came from, -1 if never seen
  std::vector<int> unseen;     // facelets no view saw
};

// Keeps each facelet's most confident sample over all views and resolves the 54 together.
// Throws std::runtime_error naming the facelets (U1..B9) that no view saw, if more than
// options.max_unseen or more than one centre (one face never seen is the colour left by the other
// five); an ambiguous or impossible reading is returned, not thrown.
MergedColours merge_and_resolve(std::span<const StickerSamples> views,
                                const MergeOptions& options = {});

}  // namespace bimanip::vision
