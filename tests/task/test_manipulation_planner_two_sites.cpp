// The manipulation planner against the brute force with two sites. Label "heavy": 17 s in
// release but 3.5 min under the sanitizers (the brute force over two sites), so release only;
// the one-site comparisons run under the sanitizers too (test_manipulation_planner.cpp).

#include <gtest/gtest.h>

#include "bimanip/task/manipulation_planner.hpp"
#include "exhaustive_plan_search.hpp"
#include "planner_fixture.hpp"

namespace bimanip::task {
namespace {

using test::Exhaustive;
using test::random_turns;
using test::ToyArmOracle;

TEST(ManipulationPlanner, MatchesExhaustiveSearchWithTransfersBetweenTwoSites) {
  // A second site, raised and rotated 30 degrees about the vertical: transfers between the sites
  // and the rotated placements are part of the search the brute force must agree with.
  const auto oracle = ToyArmOracle::facing(2.1, 120.0);
  CellLayout layout{.geometry = test::repo_grasp_geometry()};
  CubeSite raised;
  raised.position = Eigen::Vector3d(0, 0, 0.1);
  raised.rotation = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  layout.cube_sites = {CubeSite{}, raised};
  const PlanningCell cell(oracle, MotionTimeModel(test::toy_arm_models(), {}), layout);
  std::array<int, 2> at_site{};
  for (const auto& c : cell.turn_ready(cube::Face::U))
    ++at_site[static_cast<std::size_t>(Placement::from_index(c.placement).position)];
  EXPECT_GT(at_site[0], 0);
  EXPECT_GT(at_site[1], 0);  // both sites are in the search
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    auto moves = random_turns(2, seed);
    for (auto& m : moves) m.quarter_turns = m.quarter_turns == 2 ? 1 : m.quarter_turns;
    const ManipulationPlan plan = plan_optimal(cell, moves);
    ASSERT_TRUE(plan.feasible) << plan.reason;
    Exhaustive search(cell, moves);
    EXPECT_NEAR(plan.estimated_time_s, search.best(), 1e-9) << "seed " << seed;
    EXPECT_GT(search.paths(), 1);
  }
}

}  // namespace
}  // namespace bimanip::task
