#pragma once
// The acceptance check shared by the Localize trial runs: every trial either found the cube
// right or reported a failure; none returned a wrong pose or misread a facelet as a success;
// and at least `min_found` of them found it (without a floor, "no cube found" every time would
// pass).

#include <gtest/gtest.h>

namespace bimanip::vision::test {

template <typename Tally>
void expect_right_or_reported(const Tally& t, int trials, int min_found) {
  EXPECT_EQ(t.trials, trials);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_EQ(t.facelets_wrong, 0);
  EXPECT_EQ(t.found + t.failures_reported, t.trials);
  EXPECT_GE(t.found, min_found) << "of " << t.trials << " trials";
}

}  // namespace bimanip::vision::test
