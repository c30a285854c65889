#pragma once
// `bimanip run --symbolic --seed N` prints the seeded random cube, a solution with its move count
// and a verdict: each is checked here against an independent computation.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cli_runner.hpp"

namespace bimanip::test {

// Whether `moves` take the cube `facelets` to solved.
inline bool solves(const std::string& facelets, const std::string& moves) {
  cube::CubieCube c = cube::parse_facelets(facelets);
  for (cube::FaceTurn t : cube::parse_face_turns(moves)) cube::apply(c, t);
  return c.is_solved();
}

inline void expect_symbolic_run_verifies(std::uint64_t seed) {
  const auto r = run_cli("run --symbolic --seed " + std::to_string(seed));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, ::testing::HasSubstr("verified"));
  std::istringstream in(r.out);
  std::string cube_line, solution_line;
  std::getline(in, cube_line);
  std::getline(in, solution_line);
  const std::string facelets = cube::to_facelets(cube::random_cube(seed));
  EXPECT_EQ(cube_line, "cube:     " + facelets);
  // "solution: <moves>  (<n> moves, <t> ms)"
  const std::string prefix = "solution: ";
  const auto paren = solution_line.find("  (");
  ASSERT_EQ(solution_line.rfind(prefix, 0), 0u) << solution_line;
  ASSERT_NE(paren, std::string::npos) << solution_line;
  const std::string moves = solution_line.substr(prefix.size(), paren - prefix.size());
  EXPECT_EQ(solution_line.substr(paren + 3, solution_line.find(' ', paren + 3) - paren - 3),
            std::to_string(cube::parse_face_turns(moves).size()))
      << solution_line;
  EXPECT_TRUE(solves(facelets, moves)) << solution_line;
}

}  // namespace bimanip::test
