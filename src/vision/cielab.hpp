#pragma once
// CIELAB (D65 white) from linear sRGB light, for colour distances computed many times per image
// (OpenCV's cvtColor is built for whole images).

#include <array>
#include <cmath>

namespace bimanip::vision {

// Linear-light sRGB, each channel 0..1, to L* (0..100), a*, b*.
inline std::array<double, 3> linear_rgb_to_lab(const std::array<double, 3>& rgb) {
  const double x = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
  const double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
  const auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  const double fx = f(x), fy = f(y), fz = f(z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

}  // namespace bimanip::vision
