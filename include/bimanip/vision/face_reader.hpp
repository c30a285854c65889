#pragma once
// Reading a cube from six photos, one face each, every photo held as in the usual net: U with the
// B face at the top of the image, R F L B with U at the top, D with F at the top (a tilt or roll
// under 45° is fine). The face should fill a fair part of the photo; any size up to full HD.

#include <array>
#include <opencv2/core.hpp>

#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/face_grid.hpp"
#include "bimanip/vision/grid_detector.hpp"

namespace bimanip::vision {

// The face grid of one photo, upright: the largest grid found. Throws std::runtime_error naming
// `face` if no grid is found.
FaceGrid read_face(const cv::Mat& bgr, char face, const GridDetectorOptions& options = {});

struct CubeFromFaces {
  std::array<FaceGrid, 6> grids;  // URFDLB
  ColourReading reading;
};

// Photos in URFDLB order.
CubeFromFaces read_cube_faces(const std::array<cv::Mat, 6>& photos,
                              const GridDetectorOptions& options = {},
                              const ResolverOptions& resolver = {});

}  // namespace bimanip::vision
