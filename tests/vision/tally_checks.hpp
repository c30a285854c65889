#pragma once
// The acceptance check shared by the Localize trial runs: every trial either found the cube
// right or reported a failure; none returned a wrong pose or misread a facelet as a success.

#include <gtest/gtest.h>

namespace bimanip::vision::test {

template <typename Tally>
void expect_right_or_reported(const Tally& t, int trials) {
  EXPECT_EQ(t.trials, trials);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_EQ(t.facelets_wrong, 0);
  EXPECT_EQ(t.found + t.failures_reported, t.trials);
}

}  // namespace bimanip::vision::test
