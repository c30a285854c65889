#include "bimanip/vision/posed_views_reader.hpp"

#include <stdexcept>
#include <string>

namespace bimanip::vision {

MergedColours read_posed_views(std::span<const PosedView> views, const CubeGeometry& geometry,
                               const PosedViewsOptions& o) {
  if (views.empty()) throw std::invalid_argument("read_posed_views: no views");
  std::vector<StickerSamples> samples;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const PosedView& v = views[i];
    SamplerOptions so = o.sampler;
    so.occluders.insert(so.occluders.end(), v.occluders.begin(), v.occluders.end());
    try {
      samples.push_back(sample_stickers(v.image, v.camera, geometry, v.T_world_cube, so));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("read_posed_views: view " + std::to_string(i) + ": " + e.what());
    }
  }
  return merge_and_resolve(samples, o.merge);
}

}  // namespace bimanip::vision
