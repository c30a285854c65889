// Localize on MuJoCo renders of the simulated cell (the acceptance run is the slow one).

#include <gtest/gtest.h>

#include "sim_localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

// From arm1's eye-in-hand camera, the view `bimanip run` localizes from (the global camera finds
// none: see SimLocalizeSlow). Measured 12 of 20 on seed 1 (2026-12-21, 0 wrong); the floor leaves
// two trials' room for renderers that rasterize differently.
TEST(SimLocalize, FindsTheCubeOrSaysItCannot) {
  test::expect_right_or_reported(test::run_sim_localize_trials(20, 1, true, true), 20, 10);
}

}  // namespace
}  // namespace bimanip::vision
