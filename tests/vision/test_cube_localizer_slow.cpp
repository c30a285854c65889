// The acceptance run: 200 seeded random poses, lighting and noise levels (label `slow`).

#include <gtest/gtest.h>

#include "localize_trials.hpp"

namespace bimanip::vision {
namespace {

TEST(CubeLocalizerSlow, TwoHundredRandomScenes) {
  const test::LocalizeTally t = test::run_localize_trials(200, 2026, true);
  EXPECT_EQ(t.trials, 200);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_EQ(t.facelets_wrong, 0);
  EXPECT_EQ(t.found + t.failures_reported, t.trials);
}

}  // namespace
}  // namespace bimanip::vision
