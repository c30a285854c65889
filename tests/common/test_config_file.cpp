#include "bimanip/common/config_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace {

using bimanip::common::default_config_file;

TEST(DefaultConfigFile, TheEnvironmentVariableWins) {
  ::setenv("BIMANIP_TEST_CONFIG", "/somewhere/cell.yaml", 1);
  EXPECT_EQ(default_config_file("BIMANIP_TEST_CONFIG", "cell.yaml"), "/somewhere/cell.yaml");
  ::unsetenv("BIMANIP_TEST_CONFIG");
}

TEST(DefaultConfigFile, ABuildTreeFindsTheSourceTreesConfig) {
  const std::filesystem::path p = default_config_file("BIMANIP_TEST_CONFIG_UNSET", "cell.yaml");
  EXPECT_TRUE(std::filesystem::exists(p)) << p;
  EXPECT_EQ(p.parent_path().filename(), "config");
}

TEST(DefaultConfigFile, AFileTheSourceTreeLacksIsLookedForInTheInstalledData) {
  const std::filesystem::path p = default_config_file("BIMANIP_TEST_CONFIG_UNSET", "no-such.yaml");
  EXPECT_EQ(p.filename(), "no-such.yaml");
  EXPECT_EQ(p.parent_path().parent_path().filename(), "bimanip");  // <datadir>/bimanip/config
}

}  // namespace
