#include "bimanip/vision/face_grid.hpp"

namespace bimanip::vision {

int FaceGrid::detected_count() const {
  int n = 0;
  for (bool d : detected) n += d ? 1 : 0;
  return n;
}

FaceGrid rotate_grid(const FaceGrid& grid, int quarter_turns) {
  FaceGrid out = grid;
  for (int t = 0; t < ((quarter_turns % 4) + 4) % 4; ++t) {
    const FaceGrid in = out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int from = r * 3 + c, to = c * 3 + (2 - r);  // (row, col) -> (col, 2 - row)
        out.centres[to] = in.centres[from];
        out.detected[to] = in.detected[from];
        out.colours[to] = in.colours[from];
      }
    // New lattice (x', y') = (-y, x), so old (x, y) = (y', -x').
    const cv::Matx33d new_to_old(0, 1, 0, -1, 0, 0, 0, 0, 1);
    out.homography = in.homography * new_to_old;
  }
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
