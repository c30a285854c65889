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

}  // namespace
}  // namespace bimanip::vision
