// Heavy solver checks (label slow): optimal mode on 13-14 move scrambles, superflip.

#include <gtest/gtest.h>

#include <iostream>

#include "bimanip/cube/optimal_solver.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

TEST(OptimalSolverSlow, ScramblesOfThirteenAndFourteenMoves) {
  OptimalSolver optimal;
  std::mt19937_64 rng(2024);
  for (int len : {13, 14}) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    SolveOptions o;
    o.optimal = true;
    o.time_limit_ms = 600000;
    const Solution s = optimal.solve(c, o);
    EXPECT_TRUE(solves(c, s.turns));
    EXPECT_LE(static_cast<int>(s.turns.size()), len);
    std::cout << len << "-move scramble: optimal " << s.turns.size() << " in " << s.elapsed_ms
              << " ms\n";
  }
}

SolveOptions first_solution(int max_length) {
  SolveOptions o;
  o.max_length = max_length;
  o.target_length = max_length;
  o.time_limit_ms = 120000;
  return o;
}

TEST(TwoPhaseSolverSlow, SuperflipIsSolvedInTwentyMoves) {
  CubieCube superflip;
  superflip.eo.fill(1);
  TwoPhaseSolver solver;
  const Solution s = solver.solve(superflip, first_solution(20));
  EXPECT_TRUE(solves(superflip, s.turns));
  EXPECT_EQ(s.turns.size(), 20U);  // 20 is its distance (Reid 1995): never less
}

}  // namespace
}  // namespace bimanip::cube
