#include <gtest/gtest.h>

#include "bimanip/cube/random_cube.hpp"
#include "cube/axis_view.hpp"
#include "cube/coordinates.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {
namespace {

TEST(AxisView, ReadsTheRotatedCubesCoordinates) {
  std::mt19937_64 rng(8);
  for (int i = 0; i < 500; ++i) {
    const CubieCube c = i == 0 ? CubieCube{} : random_cube(rng);
    for (int k = 0; k < kAxes; ++k) {
      const CubieCube r = rotate_axis(c, k);
      const AxisCoordinates a = axis_views()[k].coordinates(c);
      ASSERT_EQ(a.twist, twist(r)) << i << " axis " << k;
      ASSERT_EQ(a.flip, flip(r)) << i << " axis " << k;
      ASSERT_EQ(a.slice, slice(r)) << i << " axis " << k;
      ASSERT_EQ(a.corner_comb, corner_comb(r)) << i << " axis " << k;
    }
  }
}

}  // namespace
}  // namespace bimanip::cube
