#pragma once
// Which sticker colour each face carries, needed only where no centre sticker is at hand to name
// a face (Localize tells faces apart by the colour of the one centre it sees).

#include <array>

#include "bimanip/vision/colour_resolver.hpp"

namespace bimanip::vision {

struct ColourScheme {
  // sRGB under neutral light, URFDLB: the Western scheme (U white, R red, F green, D yellow,
  // L orange, B blue) by default.
  std::array<StickerRgb, 6> rgb{
      {{235, 235, 230}, {185, 20, 30}, {0, 155, 72}, {255, 213, 0}, {255, 100, 0}, {0, 70, 173}}};
};

}  // namespace bimanip::vision
