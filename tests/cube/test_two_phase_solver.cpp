#include <gtest/gtest.h>

#include <set>

#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "cube/coordinates.hpp"
#include "solver_test_support.hpp"

namespace bimanip::cube {
namespace {

// Budgets are generous: the tests check behaviour, never speed (CI machines are shared).
constexpr double kBudgetMs = 20000;

SolveOptions first_solution(int max_length = 21) {
  SolveOptions o;
  o.max_length = max_length;
  o.target_length = max_length;
  o.time_limit_ms = kBudgetMs;
  return o;
}

TEST(TwoPhaseSolver, SolvedCubeGivesTheEmptySolution) {
  TwoPhaseSolver solver;
  const Solution s = solver.solve(CubieCube{}, first_solution());
  EXPECT_TRUE(s.turns.empty());
}

TEST(TwoPhaseSolver, RandomStatesAreSolvedWithinTheMaximumLength) {
  TwoPhaseSolver solver;
  std::mt19937_64 rng(42);
  for (int i = 0; i < 8; ++i) {
    const CubieCube c = random_cube(rng);
    const Solution s = solver.solve(c, first_solution(21));
    EXPECT_TRUE(solves(c, s.turns)) << i;
    EXPECT_LE(s.turns.size(), 21U);
    EXPECT_FALSE(s.stopped_on_budget);
  }
}

TEST(TwoPhaseSolver, ShortScramblesGetSolutionsNoLongerThanTheScramble) {
  TwoPhaseSolver solver;
  std::mt19937_64 rng(1);
  for (int len = 1; len <= 7; ++len) {
    const CubieCube c = test::apply_all(test::random_scramble(rng, len));
    SolveOptions o;
    o.time_limit_ms = kBudgetMs;
    const Solution s = solver.solve(c, o);
    EXPECT_TRUE(solves(c, s.turns));
    EXPECT_LE(static_cast<int>(s.turns.size()), len);
    // The search ran to exhaustion, so the answer is proven shortest.
    EXPECT_TRUE(s.optimal_proven) << len;
  }
}

TEST(TwoPhaseSolver, MaxLengthIsRespectedAndAnImpossibleOneIsAnError) {
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{17});
  const Solution s = solver.solve(c, first_solution(20));
  EXPECT_LE(s.turns.size(), 20U);
  SolveOptions o;
  o.max_length = 6;  // a random state is ~18 moves away
  o.time_limit_ms = kBudgetMs;
  EXPECT_THROW(solver.solve(c, o), SolveError);
  try {
    solver.solve(c, o);
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("no solution of at most 6 moves exists"),
              std::string::npos)
        << e.what();
  }
}

TEST(TwoPhaseSolver, StopsOnTheBudgetWhenNoTargetIsGiven) {
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{23});
  SolveOptions o;
  o.time_limit_ms = 50;  // a random state cannot be proven optimal by two-phase search in 50 ms
  try {
    const Solution s = solver.solve(c, o);
    EXPECT_TRUE(s.stopped_on_budget);
    EXPECT_FALSE(s.optimal_proven);
    EXPECT_TRUE(solves(c, s.turns));
  } catch (const SolveError& e) {
    // Only a very slow machine finds nothing in 50 ms; that must be reported as a time-out.
    EXPECT_NE(std::string(e.what()).find("time limit"), std::string::npos) << e.what();
  }
}

TEST(TwoPhaseSolver, AThreadCpuBudgetAlsoEndsTheSearch) {
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{23});
  SolveOptions o;
  o.time_limit_ms = 30;
  o.budget_clock = BudgetClock::ThreadCpu;
  try {
    const Solution s = solver.solve(c, o);
    EXPECT_TRUE(s.stopped_on_budget);
    EXPECT_TRUE(solves(c, s.turns));
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("time limit"), std::string::npos) << e.what();
  }
}

TEST(TwoPhaseSolver, TargetLengthEndsTheSearchEarly) {
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{29});
  SolveOptions o;
  o.target_length = 21;
  o.time_limit_ms = kBudgetMs;
  const Solution s = solver.solve(c, o);
  EXPECT_FALSE(s.stopped_on_budget);
  EXPECT_LE(s.turns.size(), 21U);
}

TEST(TwoPhaseSolver, RejectsBadRequests) {
  TwoPhaseSolver solver;
  SolveOptions o;
  o.max_length = -1;
  EXPECT_THROW(solver.solve(CubieCube{}, o), SolveError);
  o.max_length = 21;
  o.time_limit_ms = 0;
  EXPECT_THROW(solver.solve(CubieCube{}, o), SolveError);
}

TEST(TwoPhaseSolver, AlternativesAreDistinctVerifiedAndShortestFirst) {
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{31});
  const std::vector<Solution> alts = solver.alternatives(c, 20, 2, 300);
  ASSERT_FALSE(alts.empty());
  std::set<std::vector<int>> distinct;
  for (std::size_t i = 0; i < alts.size(); ++i) {
    EXPECT_TRUE(solves(c, alts[i].turns));
    EXPECT_LE(alts[i].turns.size(), alts.front().turns.size() + 2);
    if (i > 0) {
      EXPECT_GE(alts[i].turns.size(), alts[i - 1].turns.size());
    }
    std::vector<int> key;
    for (FaceTurn t : alts[i].turns) key.push_back(move_index(t));
    distinct.insert(key);
  }
  EXPECT_EQ(distinct.size(), alts.size());
  EXPECT_GT(alts.size(), 1U);
}

TEST(TwoPhaseSolver, ANodeBudgetGivesTheSameAlternativesWhateverTheClock) {
  // The budget in nodes ends the search, never the (far) time limit: the same solutions on a
  // loaded machine as on an idle one. A larger budget finds none longer.
  TwoPhaseSolver solver;
  const CubieCube c = random_cube(std::uint64_t{31});
  const auto keys = [](const std::vector<Solution>& alts) {
    std::vector<std::vector<int>> out;
    for (const Solution& s : alts) {
      out.emplace_back();
      for (FaceTurn t : s.turns) out.back().push_back(move_index(t));
    }
    return out;
  };
  const std::vector<Solution> a = solver.alternatives(c, 8, 2, 60000, 21, 200000);
  const std::vector<Solution> b = solver.alternatives(c, 8, 2, 60000, 21, 200000);
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a.front().stopped_on_budget);
  EXPECT_EQ(a.front().nodes, 200000);
  EXPECT_EQ(keys(a), keys(b));
  const std::vector<Solution> more = solver.alternatives(c, 8, 2, 60000, 21, 2000000);
  EXPECT_LE(more.front().turns.size(), a.front().turns.size());
}

}  // namespace
}  // namespace bimanip::cube
