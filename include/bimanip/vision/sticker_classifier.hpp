#pragma once
// Names the colours of a few visible stickers (fewer than a whole cube) against a known colour
// scheme, under unknown white balance: alternately labels each sticker with the nearest scheme
// colour (CIELAB, lightness down-weighted) and fits per-channel gains in linear light that map the
// labelled stickers onto their scheme colours.

#include <vector>

#include "bimanip/vision/colour_scheme.hpp"

namespace bimanip::vision {

// Face index (URFDLB, the face whose colour it is) of each sticker; weights 0..1 per sticker.
std::vector<int> classify_stickers(const std::vector<StickerRgb>& rgb,
                                   const std::vector<double>& weights, const ColourScheme& scheme);

}  // namespace bimanip::vision
