#include <gtest/gtest.h>

#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

SolveOptions optimal_options(double time_limit_ms = 120000) {
  SolveOptions o;
  o.optimal = true;
  o.time_limit_ms = time_limit_ms;
  return o;
}

TEST(OptimalSolver, KnownOptimalCases) {
  OptimalSolver solver;
  EXPECT_TRUE(solver.solve(CubieCube{}, optimal_options()).turns.empty());
  // Pons asinorum (the checkerboard): 6 half turns, optimal.
  const CubieCube pons = test::apply_all(
      {{Face::R, 2}, {Face::L, 2}, {Face::U, 2}, {Face::D, 2}, {Face::F, 2}, {Face::B, 2}});
  const Solution s = solver.solve(pons, optimal_options());
  EXPECT_EQ(s.turns.size(), 6U);
  EXPECT_TRUE(s.optimal_proven);
  // R U R' U' cannot be done in fewer than 4.
  const CubieCube sexy = test::apply_all({{Face::R, 1}, {Face::U, 1}, {Face::R, 3}, {Face::U, 3}});
  EXPECT_EQ(solver.solve(sexy, optimal_options()).turns.size(), 4U);
}

TEST(OptimalSolver, AgreesWithAnExhaustiveTwoPhaseSearchOnShortScrambles) {
  OptimalSolver optimal;
  TwoPhaseSolver two_phase;
  std::mt19937_64 rng(12);
  for (int len = 3; len <= 8; ++len) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    const Solution o = optimal.solve(c, optimal_options());
    EXPECT_TRUE(solves(c, o.turns));
    EXPECT_LE(static_cast<int>(o.turns.size()), len);
    SolveOptions exhaustive;
    exhaustive.time_limit_ms = 60000;
    const Solution t = two_phase.solve(c, exhaustive);
    ASSERT_TRUE(t.optimal_proven) << len;
    EXPECT_EQ(o.turns.size(), t.turns.size()) << len;
  }
}

TEST(OptimalSolver, ScramblesOfTenToTwelveMovesAreSolvedOptimally) {
  OptimalSolver optimal;
  std::mt19937_64 rng(99);
  for (int len : {10, 11, 12}) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    const Solution o = optimal.solve(c, optimal_options());
    EXPECT_TRUE(solves(c, o.turns));
    EXPECT_TRUE(o.optimal_proven);
    EXPECT_LE(static_cast<int>(o.turns.size()), len);
    EXPECT_GE(static_cast<int>(o.turns.size()), optimal.lower_bound(c));
  }
}

// The threads split each deep iteration and keep the solution one thread would find first.
TEST(OptimalSolver, ThreadsGiveTheOneThreadAnswer) {
  OptimalSolver optimal;
  std::mt19937_64 rng(5);
  for (int len : {7, 9, 11, 12}) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    SolveOptions one = optimal_options();
    SolveOptions three = one;
    three.threads = 3;
    const Solution a = optimal.solve(c, one);
    const Solution b = optimal.solve(c, three);
    EXPECT_TRUE(solves(c, b.turns)) << len;
    EXPECT_EQ(b.turns, a.turns) << len;
  }
}

TEST(OptimalSolver, ATimeLimitEndsTheSearchWithAClearError) {
  OptimalSolver optimal;
  const CubieCube c = random_cube(std::uint64_t{5});  // ~18 moves: not provable in 1 ms
  try {
    optimal.solve(c, optimal_options(1));
    FAIL() << "expected a time-out";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("time limit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bimanip::cube
