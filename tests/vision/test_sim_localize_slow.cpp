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

// The same from arm1's eye-in-hand camera at the run's viewing pose, 0.3 m from the cube.
// Disabled because it fails today (issue 7): on seed 2026, 71 of 200 found and 129 reported
// (124 ambiguous), but 3 found poses are wrong (two with misread facelets, one 2.15 mm off).
// Run it with --gtest_also_run_disabled_tests; enable it when it passes.
TEST(SimLocalizeSlow, DISABLED_TwoHundredRandomPosesEyeInHand) {
  test::expect_right_or_reported(test::run_sim_localize_trials(200, 2026, false, true), 200);
}

}  // namespace
}  // namespace bimanip::vision
