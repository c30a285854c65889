#pragma once
// One face's 3x3 sticker grid found in an image.
//
// Lattice coordinates: sticker (row, col), 0..2, laid out so that the image of the col axis and
// the row axis form a right-handed (x right, y down) pair, as a face seen from outside does. Which
// of its four rotations the lattice is in is for the caller to settle (upright() for photos taken
// upright, the visible neighbours for Localize).

#include <array>
#include <opencv2/core.hpp>

#include "bimanip/vision/colour_resolver.hpp"

namespace bimanip::vision {

struct FaceGrid {
  std::array<cv::Point2d, 9> centres;   // image position of sticker row * 3 + col (pixels)
  std::array<bool, 9> detected{};       // seen as a sticker outline (else placed by the homography)
  std::array<StickerRgb, 9> colours{};  // median sRGB of an inner patch of each sticker
  cv::Matx33d homography;               // lattice (col - 1, row - 1), in pitches -> image pixels
  double pitch_px = 0;                  // mean distance between neighbouring sticker centres
  double residual_px = 0;               // RMS of detected centres about the fitted homography
  [[nodiscard]] int detected_count() const;
};

// The same grid with its lattice turned by `quarter_turns` x 90° (clockwise in the image):
// what was the top row becomes the right column.
FaceGrid rotate_grid(const FaceGrid& grid, int quarter_turns);

// The rotation whose rows run down the image and columns to the right (a photo held upright).
FaceGrid upright(const FaceGrid& grid);

}  // namespace bimanip::vision
