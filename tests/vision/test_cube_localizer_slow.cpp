// The acceptance run: 200 seeded random poses, lighting and noise levels (label `slow`).

#include <gtest/gtest.h>

#include "localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

TEST(CubeLocalizerSlow, TwoHundredRandomScenes) {
  test::expect_right_or_reported(test::run_localize_trials(200, 2026, true), 200);
}

}  // namespace
}  // namespace bimanip::vision
