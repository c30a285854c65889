#pragma once
// The sRGB transfer curve: 8-bit sRGB values to linear light (0..1) and back.

#include <algorithm>
#include <cmath>

namespace bimanip::vision {

inline double srgb_to_linear(double v) {
  v /= 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

inline double linear_to_srgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return 255.0 * (v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

}  // namespace bimanip::vision
