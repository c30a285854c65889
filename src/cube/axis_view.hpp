#pragma once
// The phase-1 coordinates (twist, flip, UD slice) and the corner combination of a cube seen along
// one of the three axes, R^k * c * R^-k (symmetry.hpp's rotate_axis), read straight off c
// without building the rotated cube. The optimal solver needs them at every node for a cube it
// reaches by premultiplying a move (the inverse of its position), where no move table applies.

#include <array>
#include <cstdint>

#include "bimanip/cube/cubie_cube.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {

struct AxisCoordinates {
  int twist = 0, flip = 0, slice = 0, corner_comb = 0;
};

class AxisView {
 public:
  explicit AxisView(int k);

  // (R c R^-1).co[i] = R.co[c.cp[j]] + c.co[j] + R^-1.co[i] with j = R^-1.cp[i]; edges alike.
  [[nodiscard]] AxisCoordinates coordinates(const CubieCube& c) const {
    AxisCoordinates a;
    unsigned down = 0;
    for (int i = 0; i < kCorners; ++i) {
      const int j = from_corner_[i];
      const int cubie = c.cp[j];
      if (i < kCorners - 1) {
        a.twist = 3 * a.twist + (c.co[j] + cubie_twist_[cubie] + corner_twist_[i]) % 3;
      }
      down |= static_cast<unsigned>(cubie_down_[cubie]) << i;
    }
    unsigned in_slice = 0;
    for (int i = 0; i < kEdges; ++i) {
      const int j = from_edge_[i];
      const int cubie = c.ep[j];
      if (i < kEdges - 1) a.flip = 2 * a.flip + (c.eo[j] ^ cubie_flip_[cubie] ^ edge_flip_[i]);
      in_slice |= static_cast<unsigned>(cubie_slice_[cubie]) << i;
    }
    a.slice = slice_of_mask_[in_slice];
    a.corner_comb = comb_of_mask_[down];
    return a;
  }

 private:
  static constexpr unsigned kSliceMasks = 1U << kEdges;
  static constexpr unsigned kCombMasks = 1U << kCorners;
  // R^-1's permutation and twists by place, R's twists and layer by cubie.
  std::array<std::uint8_t, kCorners> from_corner_{}, corner_twist_{}, cubie_twist_{}, cubie_down_{};
  std::array<std::uint8_t, kEdges> from_edge_{}, edge_flip_{}, cubie_flip_{}, cubie_slice_{};
  // The slice and corner-combination coordinates of the places holding slice edges (D corners).
  std::array<std::uint16_t, kSliceMasks> slice_of_mask_{};
  std::array<std::uint8_t, kCombMasks> comb_of_mask_{};
};

// The three views, built once.
const std::array<AxisView, kAxes>& axis_views();

}  // namespace bimanip::cube
