#pragma once
// Per-arm data indexed by Arm, so that an int cannot stand for an arm and arm 1 for arm 2.

#include <array>
#include <cstddef>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::effector {

// The arm that is not `arm`.
constexpr Arm other(Arm arm) { return arm == Arm::A1 ? Arm::A2 : Arm::A1; }

// One T per arm, arm1's first; an aggregate (PerArm<int>{-1, -1}), a range of the two values.
template <class T>
struct PerArm {
  std::array<T, kArms.size()> values{};

  constexpr T& operator[](Arm arm) { return values[static_cast<std::size_t>(arm)]; }
  constexpr const T& operator[](Arm arm) const { return values[static_cast<std::size_t>(arm)]; }
  [[nodiscard]] constexpr auto begin() { return values.begin(); }
  [[nodiscard]] constexpr auto end() { return values.end(); }
  [[nodiscard]] constexpr auto begin() const { return values.begin(); }
  [[nodiscard]] constexpr auto end() const { return values.end(); }
  bool operator==(const PerArm&) const = default;
};

}  // namespace bimanip::effector
