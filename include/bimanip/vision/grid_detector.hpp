#pragma once
// Finds cube faces as 3x3 grids of stickers on a dark body.
//
// Stickers are bright, roughly square blobs surrounded by darker body: candidates are the convex
// quadrilateral contours of the max(R,G,B) image at several thresholds (contrast differs with
// lighting), each corner refined by line fits along its sides, kept only if its outline is darker
// than its inside. Quads that sit one sticker pitch apart along each other's sides, with similar
// size and direction, are chained into lattices; a lattice spanning exactly 3x3 becomes a face
// grid through a homography fitted to its centres (which also places stickers hidden by glare or a
// gripper). Colours are medians of an inner patch of each sticker, in the full-resolution image.

#include <opencv2/core.hpp>
#include <vector>

#include "bimanip/vision/face_grid.hpp"

namespace bimanip::vision {

struct GridDetectorOptions {
  int max_side = 800;         // detection runs on the image scaled down to at most this size
  int min_stickers = 5;       // detected sticker outlines needed to accept a face
  double min_sticker_px = 4;  // side of the smallest sticker considered (detection scale)
  // Gaussian smoothing (sigma, pixels at detection scale) before the contours: noise of a few
  // grey levels on a bright face can break its stickers' outlines; smoothing costs corner
  // precision (over the test renderer's 50 scenes, one pose then 2.2 mm off), so 0 by default.
  double smoothing_px = 0.0;
};

std::vector<FaceGrid> detect_face_grids(const cv::Mat& bgr,
                                        const GridDetectorOptions& options = {});

// Draws the grids (outline, centres, detected vs placed stickers, row 0 / col 0 marked) on a copy.
cv::Mat draw_face_grids(const cv::Mat& bgr, const std::vector<FaceGrid>& grids);

}  // namespace bimanip::vision
