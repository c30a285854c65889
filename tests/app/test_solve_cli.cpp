// End-to-end tests of `bimanip solve`, `bimanip run` and `bimanip bench solver`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "cli_runner.hpp"
#include "symbolic_run_checks.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> output_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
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

TEST(RunCli, ScramblesSolvesAndVerifies) { expect_symbolic_run_verifies(3); }

bool finite_non_negative(const nlohmann::json& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= 0.0;
}

TEST(BenchSolverCli, PrintsOneJsonObject) {
  const auto r = run_cli("bench solver --states 3 --budgets 1,5 --no-build --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\"curve\""));
  EXPECT_THAT(r.out, HasSubstr("\"first_solution\""));
  EXPECT_THAT(r.out, HasSubstr("\"verified\""));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["states"], 3);
  EXPECT_GT(j["tables"]["bytes"].get<double>(), 0.0);
  // The first solution of every state, at most 21 moves; a median never above the p99.
  const auto& first = j["first_solution"];
  EXPECT_EQ(first["max_length"], 21);
  for (const char* key : {"median_ms", "p99_ms", "mean_ms", "cpu_median_ms", "cpu_p99_ms"})
    EXPECT_TRUE(finite_non_negative(first[key])) << key << " " << first.dump();
  EXPECT_LE(first["median_ms"].get<double>(), first["p99_ms"].get<double>());
  EXPECT_LE(first["cpu_median_ms"].get<double>(), first["cpu_p99_ms"].get<double>());
  EXPECT_GT(first["mean_length"].get<double>(), 0.0);
  EXPECT_LE(first["mean_length"].get<double>(), 21.0);
  // One point per budget, in order, each over the 3 states; every solution found is verified.
  const auto& curve = j["curve"];
  ASSERT_EQ(curve.size(), 2u) << curve.dump();
  int solved = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const auto& p = curve[i];
    EXPECT_DOUBLE_EQ(p["budget_ms"].get<double>(), i == 0 ? 1.0 : 5.0);
    EXPECT_EQ(p["states"], 3);
    const int unsolved = p["unsolved"].get<int>();
    EXPECT_GE(unsolved, 0);
    EXPECT_LE(unsolved, 3);
    solved += 3 - unsolved;
    EXPECT_TRUE(finite_non_negative(p["mean_cpu_ms"])) << p.dump();
    if (unsolved < 3) {
      EXPECT_TRUE(finite_non_negative(p["mean_ms"])) << p.dump();
      EXPECT_GT(p["mean_length"].get<double>(), 0.0) << p.dump();
    }
  }
  EXPECT_EQ(j["verified"].get<int>(), 3 + solved);
}

}  // namespace
}  // namespace bimanip::test
