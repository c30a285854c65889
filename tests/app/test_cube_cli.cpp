// End-to-end tests of the cube commands: `bimanip apply` and `bimanip scramble`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "bimanip/cube/facelet_cube.hpp"
#include "cli_runner.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CubeCli, ApplyPrintsFacelets) {
  const auto r = run_cli("apply \"M2 E2 S2\"");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "UDUDUDUDURLRLRLRLRFBFBFBFBFDUDUDUDUDLRLRLRLRLBFBFBFBFB\n");
}

TEST(CubeCli, ApplyToAGivenCubeUndoesTheScramble) {
  const auto scrambled = run_cli("apply \"(R U R' U')2 F\"");
  ASSERT_EQ(scrambled.exit_code, 0) << scrambled.out;
  const std::string facelets = lines(scrambled.out).at(0);
  const auto r = run_cli("apply \"F' (U R U' R')2\" --to " + facelets);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBB\n");
}

TEST(CubeCli, ApplyRejectsBadMovesAndBadCubes) {
  auto r = run_cli("apply \"R U Q\"");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("error: unknown move 'Q' at token 3"));
  r = run_cli("apply R --to UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("error: position 54 (B9) is 'b'"));
  r = run_cli("apply R --to UUUU");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("has 4 characters, must be 54"));
}

TEST(CubeCli, ScrambleIsDeterministicBySeed) {
  const auto a = run_cli("scramble --seed 42 --count 5");
  const auto b = run_cli("scramble --seed 42 --count 5");
  const auto c = run_cli("scramble --seed 43 --count 5");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  const auto states = lines(a.out);
  ASSERT_EQ(states.size(), 5u);
  for (const auto& s : states) EXPECT_NO_THROW(cube::parse_facelets(s)) << s;
}

TEST(CubeCli, ScrambleRejectsZeroCount) {
  const auto r = run_cli("scramble --count 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("--count"));
}

TEST(CubeCli, UnknownCommandIsNamed) {
  const auto r = run_cli("frobnicate");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("unknown command 'frobnicate'"));
}

}  // namespace
}  // namespace bimanip::test
