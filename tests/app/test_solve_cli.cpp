// End-to-end tests of `bimanip solve`, `bimanip run` and `bimanip bench solver`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cli_runner.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> output_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool solves(const std::string& facelets, const std::string& moves) {
  cube::CubieCube c = cube::parse_facelets(facelets);
  for (cube::FaceTurn t : cube::parse_face_turns(moves)) cube::apply(c, t);
  return c.is_solved();
}

TEST(SolveCli, PrintsASolutionThatSolves) {
  const std::string f = cube::to_facelets(cube::random_cube(std::uint64_t{8}));
  const auto r = run_cli("solve " + f + " --time-limit 500");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto lines = output_lines(r.out);
  ASSERT_EQ(lines.size(), 1U) << r.out;
  EXPECT_TRUE(solves(f, lines[0])) << lines[0];
  EXPECT_LE(cube::parse_face_turns(lines[0]).size(), 21U);
}

TEST(SolveCli, OptimalModeOnAShortScramble) {
  const auto scrambled = run_cli("apply \"R U2 F' L D B2\"");
  ASSERT_EQ(scrambled.exit_code, 0);
  const std::string f = output_lines(scrambled.out).at(0);
  const auto r = run_cli("solve " + f + " --optimal");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string solution = output_lines(r.out).at(0);
  EXPECT_TRUE(solves(f, solution)) << solution;
  EXPECT_EQ(cube::parse_face_turns(solution).size(), 6U) << solution;  // no shorter one exists
}

TEST(SolveCli, OptimalModeGivesTheSameAnswerOnOneOrTwoThreads) {
  const auto scrambled = run_cli("apply \"R U2 F' L D B2 R' U L2 F\"");
  ASSERT_EQ(scrambled.exit_code, 0);
  const std::string f = output_lines(scrambled.out).at(0);
  const auto one = run_cli("solve " + f + " --optimal --optimal-table off --threads 1");
  const auto two = run_cli("solve " + f + " --optimal --optimal-table off --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.out;
  ASSERT_EQ(two.exit_code, 0) << two.out;
  EXPECT_TRUE(solves(f, output_lines(one.out).at(0))) << one.out;
  EXPECT_EQ(one.out, two.out);
  EXPECT_LE(cube::parse_face_turns(output_lines(one.out).at(0)).size(), 10U);
}

TEST(SolveCli, AThreadCountBelowOneIsRejected) {
  const std::string f = cube::to_facelets(cube::random_cube(std::uint64_t{8}));
  const auto r = run_cli("solve " + f + " --optimal --threads 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("--threads"));
}

TEST(SolveCli, InvalidFaceletsAreRejected) {
  const auto r = run_cli("solve UUU");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("error:"));
}

TEST(SolveCli, BatchKeepsOrderSkipsCommentsAndFlagsInvalidLines) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto file = dir / ("bimanip-batch-" + std::to_string(::getpid()) + ".txt");
  const std::string a = cube::to_facelets(cube::random_cube(std::uint64_t{1}));
  const std::string b = cube::to_facelets(cube::random_cube(std::uint64_t{2}));
  {
    std::ofstream out(file);
    out << "# two cubes and a broken line\n"
        << a << "\n\n"
        << "UUUUUUUUU\n"
        << b << "\n";
  }
  const auto r = run_cli("solve --batch " + file.string() + " --time-limit 500");
  std::filesystem::remove(file);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const auto lines = output_lines(r.out);
  ASSERT_EQ(lines.size(), 3U) << r.out;
  EXPECT_TRUE(solves(a, lines[0]));
  EXPECT_THAT(lines[1], HasSubstr("error: line 4"));
  EXPECT_TRUE(solves(b, lines[2]));
}

TEST(SolveCli, NeedsExactlyOneInput) { EXPECT_NE(run_cli("solve").exit_code, 0); }

TEST(RunCli, ScramblesSolvesAndVerifies) {
  const auto r = run_cli("run --symbolic --seed 3");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("verified"));
}

TEST(BenchSolverCli, PrintsOneJsonObject) {
  const auto r = run_cli("bench solver --states 3 --budgets 1,5 --no-build --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\"curve\""));
  EXPECT_THAT(r.out, HasSubstr("\"first_solution\""));
  EXPECT_THAT(r.out, HasSubstr("\"verified\""));
}

}  // namespace
}  // namespace bimanip::test
