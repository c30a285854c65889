// Localize on MuJoCo renders of the simulated cell (the acceptance run is the slow one).

#include <gtest/gtest.h>

#include "sim_localize_trials.hpp"
#include "tally_checks.hpp"

namespace bimanip::vision {
namespace {

TEST(SimLocalize, FindsTheCubeOrSaysItCannot) {
  test::expect_right_or_reported(test::run_sim_localize_trials(20, 1, true), 20);
}

}  // namespace
}  // namespace bimanip::vision
