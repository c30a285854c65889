#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

namespace fs = std::filesystem;

class TableCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("bimanip-table-cache-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    file = dir / "tables.bin";
  }
  void TearDown() override { fs::remove_all(dir); }

  // A copy of the process tables stands in for a rebuild (a real one takes seconds, minutes under
  // ASan).
  SolverTables copy_builder() {
    ++builds;
    return solver_tables();
  }

  fs::path dir, file;
  int builds = 0;
};

TEST_F(TableCache, RoundTripsThroughTheFile) {
  write_table_file(file, solver_tables());
  std::string problem;
  const auto loaded = read_table_file(file, &problem);
  ASSERT_TRUE(loaded.has_value()) << problem;
  EXPECT_EQ(loaded->corners, solver_tables().corners);
  EXPECT_EQ(loaded->flip_slice_classes.rep, solver_tables().flip_slice_classes.rep);
  EXPECT_EQ(loaded->phase1.words, solver_tables().phase1.words);
}

TEST_F(TableCache, MissingFileIsBuiltAndWritten) {
  TableLoadReport report;
  load_or_build_tables(
      file, [this] { return copy_builder(); }, &report);
  EXPECT_EQ(builds, 1);
  EXPECT_FALSE(report.from_cache);
  EXPECT_EQ(report.problem, "missing");
  load_or_build_tables(
      file, [this] { return copy_builder(); }, &report);
  EXPECT_EQ(builds, 1);
  EXPECT_TRUE(report.from_cache);
}

TEST_F(TableCache, CorruptFileIsRebuiltNotTrusted) {
  write_table_file(file, solver_tables());
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    char byte = 0;
    f.read(&byte, 1);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    byte = static_cast<char>(byte ^ 0x10);
    f.write(&byte, 1);
  }
  std::string problem;
  EXPECT_FALSE(read_table_file(file, &problem).has_value());
  EXPECT_EQ(problem, "checksum mismatch");
  TableLoadReport report;
  load_or_build_tables(
      file, [this] { return copy_builder(); }, &report);
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(report.problem, "checksum mismatch");
  EXPECT_TRUE(read_table_file(file, &problem).has_value()) << "rewritten file: " << problem;
}

TEST_F(TableCache, TruncatedAndForeignFilesAreRejected) {
  write_table_file(file, solver_tables());
  fs::resize_file(file, fs::file_size(file) - 100);
  std::string problem;
  EXPECT_FALSE(read_table_file(file, &problem).has_value());
  EXPECT_EQ(problem, "truncated payload");
  std::ofstream(file, std::ios::trunc) << "hello";
  EXPECT_FALSE(read_table_file(file, &problem).has_value());
  EXPECT_EQ(problem, "truncated header");
  std::ofstream(file, std::ios::trunc) << std::string(64, 'x');
  EXPECT_FALSE(read_table_file(file, &problem).has_value());
  EXPECT_EQ(problem, "not a table file");
}

TEST_F(TableCache, StaleVersionIsRejected) {
  write_table_file(file, solver_tables());
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);  // the version follows the 8-byte magic
    const std::uint32_t old_version = 0;
    f.write(reinterpret_cast<const char*>(&old_version), sizeof old_version);
  }
  std::string problem;
  EXPECT_FALSE(read_table_file(file, &problem).has_value());
  EXPECT_NE(problem.find("stale"), std::string::npos) << problem;
}

TEST(TableCacheDir, FollowsTheEnvironment) {
  const char* saved = std::getenv("BIMANIP_CACHE_DIR");
  const std::string keep = saved != nullptr ? saved : "";
  const char* saved_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string keep_xdg = saved_xdg != nullptr ? saved_xdg : "";
  ::setenv("BIMANIP_CACHE_DIR", "/tmp/somewhere", 1);
  EXPECT_EQ(table_cache_dir(), fs::path("/tmp/somewhere"));
  ::unsetenv("BIMANIP_CACHE_DIR");
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(table_cache_dir(), fs::path("/tmp/xdg/bimanip"));
  ::unsetenv("XDG_CACHE_HOME");
  if (saved != nullptr) ::setenv("BIMANIP_CACHE_DIR", keep.c_str(), 1);
  if (saved_xdg != nullptr) ::setenv("XDG_CACHE_HOME", keep_xdg.c_str(), 1);
}

}  // namespace
}  // namespace bimanip::cube
