#include "bimanip/vision/face_grid.hpp"

namespace bimanip::vision {

int FaceGrid::detected_count() const {
  int n = 0;
  for (bool d : detected) n += d ? 1 : 0;
  return n;
}

FaceGrid rotate_grid(const FaceGrid& grid, int quarter_turns) {
  FaceGrid out = grid;
  out.centres = rotate_cells(grid.centres, quarter_turns);
  out.detected = rotate_cells(grid.detected, quarter_turns);
  out.colours = rotate_cells(grid.colours, quarter_turns);
  // A turn maps new lattice (x', y') = (-y, x), so old (x, y) = (y', -x').
  const cv::Matx33d new_to_old(0, 1, 0, -1, 0, 0, 0, 0, 1);
  for (int t = 0; t < ((quarter_turns % 4) + 4) % 4; ++t)
    out.homography = out.homography * new_to_old;
  return out;
}

FaceGrid upright(const FaceGrid& grid) {
  int best = 0;
  double best_down = -1e300;
  for (int k = 0; k < 4; ++k) {
    const FaceGrid g = rotate_grid(grid, k);
    const double down = g.centres[7].y - g.centres[1].y;
    if (down > best_down) {
      best_down = down;
      best = k;
    }
  }
  return rotate_grid(grid, best);
}

}  // namespace bimanip::vision
