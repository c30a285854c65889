// End-to-end checks of the vision commands through the built `bimanip` binary.

#include <gtest/gtest.h>

#include <fstream>

#include "../app/cli_runner.hpp"

namespace bimanip::test {
namespace {

const std::string kData = std::string(BIMANIP_SHARED_DATA_DIR) + "/cube-colours/";

TEST(ReadColoursCli, PrintsTheFaceletString) {
  const CliResult r = run_cli("read-colours " + kData + "3x3x3-random-02.txt");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "BBRLULRBFDDUURFBULDULRFRUDRFBDFDLUFBUFFRLDRDLFLLRBBDUB\n");
}

TEST(ReadColoursCli, BadInputIsAnErrorNamingIt) {
  const std::string path = testing::TempDir() + "/missing-square.json";
  std::ofstream(path) << R"({"1": [1, 2, 3]})";
  const CliResult r = run_cli("read-colours " + path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("square 2 is missing"), std::string::npos) << r.out;
}

TEST(ReadColoursCli, ImpossibleReadingExitsNonZero) {
  std::string text = "{";
  for (int i = 1; i <= 54; ++i)
    text.append(1, '"').append(std::to_string(i)).append("\": [10, 200, 30],");
  text.back() = '}';
  const std::string path = testing::TempDir() + "/all-green.json";
  std::ofstream(path) << text;
  const CliResult r = run_cli("read-colours " + path);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("impossible"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace bimanip::test
