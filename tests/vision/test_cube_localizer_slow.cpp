// The acceptance run: 200 seeded random poses, lighting and noise levels (label `slow`).

#include <gtest/gtest.h>

#include "localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

// Measured on seed 2026 (2026-12-21): 149 of 200 found (max 1.28 mm, 0.596 deg), 51 reported,
// 0 wrong. The floor leaves room for nine trials.
TEST(CubeLocalizerSlow, TwoHundredRandomScenes) {
  test::expect_right_or_reported(test::run_localize_trials(200, 2026, true), 200, 140);
}

}  // namespace
}  // namespace bimanip::vision
