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

// Per-sticker values moved as the lattice turns by `quarter_turns` x 90° (see rotate_grid).
template <typename T>
std::array<T, 9> rotate_cells(const std::array<T, 9>& cells, int quarter_turns) {
  std::array<T, 9> out = cells;
  for (int t = 0; t < ((quarter_turns % 4) + 4) % 4; ++t) {
    const std::array<T, 9> in = out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        out[c * 3 + (2 - r)] = in[r * 3 + c];  // (row, col) -> (col, 2 - row)
  }
  return out;
}

// The same grid with its lattice turned by `quarter_turns` x 90° (clockwise in the image):
// what was the top row becomes the right column.
FaceGrid rotate_grid(const FaceGrid& grid, int quarter_turns);

// The rotation whose rows run down the image and columns to the right (a photo held upright).
FaceGrid upright(const FaceGrid& grid);

}  // namespace bimanip::vision
