#include <gtest/gtest.h>

#include "bimanip/cube/cube_error.hpp"

namespace bimanip::cube {
namespace {

TEST(CubeError, CarriesFaultAndMessage) {
  const CubeError e(CubeFault::TwistedCorner, "corner URF is twisted");
  EXPECT_EQ(e.fault(), CubeFault::TwistedCorner);
  EXPECT_STREQ(e.what(), "corner URF is twisted");
  // Callers that only know std::invalid_argument still get the message.
  try {
    throw e;
  } catch (const std::invalid_argument& base) {
    EXPECT_STREQ(base.what(), "corner URF is twisted");
  }
}

TEST(CubeError, EveryFaultHasItsOwnName) {
  EXPECT_EQ(fault_name(CubeFault::WrongLength), "WrongLength");
  EXPECT_EQ(fault_name(CubeFault::Parity), "Parity");
  for (int a = 0; a <= static_cast<int>(CubeFault::Parity); ++a)
    for (int b = a + 1; b <= static_cast<int>(CubeFault::Parity); ++b)
      EXPECT_NE(fault_name(static_cast<CubeFault>(a)), fault_name(static_cast<CubeFault>(b)));
}

}  // namespace
}  // namespace bimanip::cube
