#pragma once
// Names the colours of a few visible stickers (fewer than a whole cube) against a known colour
// scheme, under unknown white balance and exposure.
//
// Each sticker is compared with what each scheme colour would look like in the image: the scheme
// colour times per-channel gains (the white balance, shared by the image) times a brightness (its
// shading), clipped where the sensor saturates. The brightness is fitted per sticker from its
// brightest unsaturated channel, but kept within a band about its face's (stickers on one face are
// lit alike): a saturated sticker's colour alone says little (an overexposed orange looks yellow,
// and a yellow saturated in red and green could be a far brighter orange). Labels and gains are
// fitted alternately. Distances are CIELAB with lightness down-weighted. A sticker whose best
// colour is not clearly nearer than the next, or is far from every colour, is uncertain.

#include <vector>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/vision/colour_scheme.hpp"

namespace bimanip::vision {

struct ClassifierOptions {
  double lightness_weight = 0.5;
  double saturated = 250;      // an 8-bit channel value at or above this is clipped
  double shading_band = 1.6;   // a sticker's brightness within this factor of its face's
  double min_margin = 1.5;     // the runner-up colour at least this many times as far...
  double min_gap = 8.0;        // ...and this much farther (CIELAB units)...
  double max_distance = 45.0;  // ...and the best one at most this far, else uncertain
};

struct StickerLabel {
  cube::Face face = cube::Face::U;  // the face whose colour the sticker shows
  double distance = 0;   // to that colour as predicted in this image (CIELAB)
  double runner_up = 0;  // to the next-nearest colour
  bool certain = false;
};

// `weights` 0..1 per sticker (how far to trust it for the gains); `groups[i]` the face (grid) the
// sticker lies on, any ids. All three vectors must have rgb's length (std::invalid_argument).
std::vector<StickerLabel> classify_stickers(const std::vector<StickerRgb>& rgb,
                                            const std::vector<double>& weights,
                                            const std::vector<int>& groups,
                                            const ColourScheme& scheme,
                                            const ClassifierOptions& options = {});

}  // namespace bimanip::vision
