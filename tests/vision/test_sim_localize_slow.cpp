// The acceptance run on MuJoCo renders: 200 seeded random cube poses, lighting and noise
// levels in the global camera's view (label `slow`).

#include <gtest/gtest.h>

#include "sim_localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

// The global camera, 1.05 m away, sees stickers 10 px across: it sees the cube but cannot hold
// a pose to 2 mm / 1 deg, so it finds none (docs/benchmarks.md, "MuJoCo renders, global camera")
// and the floor is on the trials where the cube was seen (a reported failure other than "no cube
// found"). Measured on seed 2026 (2026-12-21): 0 found; 171 seen (157 ambiguous: one face seen,
// 14 too uncertain), 29 no cube found. Floor 160.
TEST(SimLocalizeSlow, TwoHundredRandomPoses) {
  const auto t = test::run_sim_localize_trials(200, 2026, false);
  test::expect_right_or_reported(t, 200, 0);
  EXPECT_GE(t.trials - t.no_cube, 160);
}

// The same from arm1's eye-in-hand camera at the run's viewing pose, 0.3 m from the cube. On seed
// 2026: 144 of 200 found (max 0.63 mm, 0.45 deg), 56 reported (44 ambiguous, nearly all views where
// only one face is seen well enough to detect: its four turns fit alike; 8 too uncertain). The
// floor leaves a few trials' room for renderers that rasterize differently.
TEST(SimLocalizeSlow, TwoHundredRandomPosesEyeInHand) {
  test::expect_right_or_reported(test::run_sim_localize_trials(200, 2026, false, true), 200, 135);
}

}  // namespace
}  // namespace bimanip::vision
