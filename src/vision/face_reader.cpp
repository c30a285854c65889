#include "bimanip/vision/face_reader.hpp"

#include <stdexcept>
#include <string>

namespace bimanip::vision {

FaceGrid read_face(const cv::Mat& bgr, char face, const GridDetectorOptions& options) {
  const std::vector<FaceGrid> grids = detect_face_grids(bgr, options);
  if (grids.empty())
    throw std::runtime_error(std::string("no 3x3 sticker grid found in the photo of face ") + face);
  const FaceGrid* best = &grids.front();
  for (const FaceGrid& g : grids)
    if (g.pitch_px > best->pitch_px) best = &g;
  return upright(*best);
}

CubeFromFaces read_cube_faces(const std::array<cv::Mat, 6>& photos,
                              const GridDetectorOptions& options, const ResolverOptions& resolver) {
  CubeFromFaces out;
  CubeColours colours{};
  StickerWeights weights{};
  for (int f = 0; f < 6; ++f) {
    out.grids[f] = read_face(photos[f], "URFDLB"[f], options);
    for (int i = 0; i < 9; ++i) {
      colours[f * 9 + i] = out.grids[f].colours[i];
      // A sticker whose outline was not found may be covered (a finger, glare): trust it little.
      weights[f * 9 + i] = out.grids[f].detected[i] ? 1.0 : 0.1;
    }
  }
  out.reading = resolve_colours(colours, weights, resolver);
  return out;
}

}  // namespace bimanip::vision
