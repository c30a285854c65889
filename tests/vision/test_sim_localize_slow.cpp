// The acceptance run on MuJoCo renders: 200 seeded random cube poses, lighting and noise
// levels in the global camera's view (label `slow`).

#include <gtest/gtest.h>

#include "sim_localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

TEST(SimLocalizeSlow, TwoHundredRandomPoses) {
  test::expect_right_or_reported(test::run_sim_localize_trials(200, 2026, false), 200);
}

// The same from arm1's eye-in-hand camera at the run's viewing pose, 0.3 m from the cube. On seed
// 2026: 144 of 200 found (max 0.63 mm, 0.45 deg), 56 reported (44 ambiguous, nearly all views where
// only one face is seen well enough to detect: its four turns fit alike; 8 too uncertain). The
// floor leaves a few trials' room for renderers that rasterize differently.
TEST(SimLocalizeSlow, TwoHundredRandomPosesEyeInHand) {
  const auto t = test::run_sim_localize_trials(200, 2026, false, true);
  test::expect_right_or_reported(t, 200);
  EXPECT_GE(t.found, 135);
}

}  // namespace
}  // namespace bimanip::vision
