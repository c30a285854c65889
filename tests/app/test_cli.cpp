#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace bimanip::test {
namespace {

TEST(Cli, PrintsVersion) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("bimanip 0.1.0"), std::string::npos) << r.out;
}


}  // namespace
}  // namespace bimanip::test
