// gnuplot draws the command's plots from the scripts it writes; a missing gnuplot or a failing
// script is an error naming it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/gnuplot.hpp"
#include "app/media_checks.hpp"

namespace bimanip::app {
namespace {

using ::testing::HasSubstr;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Gnuplot, DrawsThePngItsScriptNamesInTheScriptsDirectory) {
  const auto dir = fresh_dir("gnuplot_draws");
  std::ofstream(dir / "data.csv") << "x,y\n0,0\n1,1\n2,4\n";
  run_gnuplot(
      (dir / "line.gp").string(),
      gnuplot_png_header("line.png", 320, 200) +
          "set datafile separator ','\nset datafile columnheaders\n"
          "plot 'data.csv' using 1:2 with lines lw 3 lc rgb '#c82828' title \"a \\\"b\\\"\"\n");
  EXPECT_EQ(test::png_size((dir / "line.png").string()), std::make_pair(320, 200));
  EXPECT_TRUE(std::filesystem::exists(dir / "line.gp"));  // kept, to redraw by hand
  // The series is drawn in its colour.
  EXPECT_GT(test::count_colour(test::png_pixels((dir / "line.png").string()), {200, 40, 40}), 100);
}

TEST(Gnuplot, AFailingScriptIsReportedWithWhatGnuplotSaid) {
  const auto dir = fresh_dir("gnuplot_fails");
  try {
    run_gnuplot((dir / "bad.gp").string(),
                gnuplot_png_header("bad.png", 320, 200) + "plot 'no-such-file.csv' using 1:2\n");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.gp': gnuplot exited with 1"));
    EXPECT_THAT(e.what(), HasSubstr("no-such-file.csv"));
  }
}

TEST(Gnuplot, AMissingGnuplotNamesItsPackage) {
  setenv("BIMANIP_GNUPLOT", "/nonexistent/gnuplot", 1);
  EXPECT_THROW(
      {
        try {
          check_gnuplot();
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr("install Debian's gnuplot-nox"));
          throw;
        }
      },
      std::runtime_error);
  unsetenv("BIMANIP_GNUPLOT");
  EXPECT_NO_THROW(check_gnuplot());
}

TEST(Gnuplot, QuotesStrings) { EXPECT_EQ(gnuplot_quote(R"(a "b" \c)"), R"(a \"b\" \\c)"); }

}  // namespace
}  // namespace bimanip::app
