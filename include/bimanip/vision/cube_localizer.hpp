#pragma once
// Localize: the cube's pose in the world from one colour image of a calibrated camera.
//
// Face grids are found (grid_detector.hpp); the colour of each grid's centre sticker names its face
// (sticker_classifier.hpp against the colour scheme), which fixes the 24-fold symmetry up to each
// grid's four in-plane turns. For every turn of the best-seen grid, IPPE on its sticker centres
// gives candidate poses; the other grids take the turn that agrees with each, and Levenberg-
// Marquardt refines the pose on all detected sticker centres (centres, not corners: they do not
// move with sticker size or edge blur). The best hypothesis must beat every other one clearly,
// else the result is "ambiguous" (always so with a single face seen: its four turns fit equally).
// A pose whose predicted error is over 2 mm or 1° is "pose too uncertain" (a cube a few dozen
// pixels across: depth is poorly fixed by its size in the image).

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include <optional>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/vision/colour_scheme.hpp"
#include "bimanip/vision/cube_geometry.hpp"
#include "bimanip/vision/grid_detector.hpp"

namespace bimanip::vision {

struct LocalizeOptions {
  ColourScheme scheme;
  GridDetectorOptions detector;
  double max_rms_px = 1.5;          // a fit worse than this is no cube
  double ambiguity_ratio = 2.0;     // the runner-up's RMS must be this many times the best's...
  double ambiguity_floor_px = 1.0;  // ...and at least this much worse
  // A pose whose predicted error (this many standard deviations, from the fit's Jacobian and
  // residuals) exceeds these is reported as too uncertain rather than returned.
  double sigmas = 2.5;
  // With two faces seen, the rotation's errors have a heavier tail than the estimate (made for
  // independent centre errors; a steep face's are correlated): on 200 MuJoCo eye-in-hand views
  // they reached 5.0 sigmas, against 2.7 with three faces. Their angle is held to this many.
  double two_face_angle_sigmas = 5.0;
  double max_position_error_m = 0.002;
  double max_angle_error_rad = 1.0 * M_PI / 180.0;
  double min_noise_px = 0.1;  // floor of the centre noise (a near-perfect fit is not exact)
  // Where the cube is expected (world), e.g. where a hand's kinematics put it: only poses within
  // the gates are candidates. One face seen fits four rotations about its normal equally well;
  // a prior a few degrees off picks the one it is near, which a single view cannot.
  std::optional<Eigen::Isometry3d> expected_T_world_cube;
  double expected_gate_m = 0.03;
  double expected_gate_rad = 20.0 * M_PI / 180.0;
};

struct SeenFace {
  cube::Face face = cube::Face::U;
  std::string facelets;  // its 9 stickers' colours as face letters, net order; '?' not read
                         // (not seen whole, or its colour not clearly one face's)
  std::array<bool, 9> detected{};
};

struct CubePose {
  bool found = false;
  std::string failure;  // "no cube found", "ambiguous: ...", ... when !found
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_camera_cube = Eigen::Isometry3d::Identity();
  double confidence = 0;  // 0..1
  double rms_px = 0;      // reprojection RMS of the sticker centres
  double runner_up_rms_px = 0;
  double position_sigma_m = 0;  // standard deviation of the cube centre (largest axis)
  double angle_sigma_rad = 0;   // and of the rotation
  int points = 0;               // sticker centres used
  std::vector<SeenFace> faces;
};

// `geometry` is the cube's (its edge from the cell: robot::CellModel::cube_size_m): a wrong edge
// scales the pose's distance from the camera.
CubePose localize_cube(const cv::Mat& bgr, const effector::CameraInfo& camera,
                       const CubeGeometry& geometry, const LocalizeOptions& options = {});

}  // namespace bimanip::vision
