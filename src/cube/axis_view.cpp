#include "cube/axis_view.hpp"

#include "cube/coordinates.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {

AxisView::AxisView(int k) {
  const CubieCube& r = axis_rotation(k);
  const CubieCube& ri = axis_rotation_inverse(k);
  for (int i = 0; i < kCorners; ++i) {
    from_corner_[i] = ri.cp[i];
    corner_twist_[i] = ri.co[i];
    cubie_twist_[i] = r.co[i];
    cubie_down_[i] = r.cp[i] >= DFR ? 1 : 0;
  }
  for (int i = 0; i < kEdges; ++i) {
    from_edge_[i] = ri.ep[i];
    edge_flip_[i] = ri.eo[i];
    cubie_flip_[i] = r.eo[i];
    cubie_slice_[i] = r.ep[i] >= FR ? 1 : 0;
  }
  for (unsigned mask = 0; mask < kSliceMasks; ++mask) {
    CubieCube c;
    for (int i = 0; i < kEdges; ++i) c.ep[i] = (mask >> i & 1U) != 0 ? FR : UR;
    slice_of_mask_[mask] = static_cast<std::uint16_t>(slice(c));
  }
  for (unsigned mask = 0; mask < kCombMasks; ++mask) {
    CubieCube c;
    for (int i = 0; i < kCorners; ++i) c.cp[i] = (mask >> i & 1U) != 0 ? DFR : URF;
    comb_of_mask_[mask] = static_cast<std::uint8_t>(corner_comb(c));
  }
}

const std::array<AxisView, kAxes>& axis_views() {
  static const std::array<AxisView, kAxes> views{AxisView(0), AxisView(1), AxisView(2)};
  return views;
}

}  // namespace bimanip::cube
