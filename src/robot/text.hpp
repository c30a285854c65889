#pragma once
// Number formatting for the layer's error messages (fixed decimals, degrees beside radians).

#include <numbers>
#include <sstream>
#include <string>

namespace bimanip::robot::text {

inline std::string fixed(double v, int precision = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

inline double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace bimanip::robot::text
