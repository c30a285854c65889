// The programs the command drives (ffmpeg, gnuplot) as child processes: a missing one is named
// with its Debian package, a failing one with its exit status and last lines, and a reader that
// exited makes writes fail instead of killing this process with SIGPIPE.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "app/child_process.hpp"

namespace bimanip::app {
namespace {

using ::testing::HasSubstr;

TEST(ChildProcess, AMissingProgramIsNamedWithItsPackageAndVariable) {
  setenv("BIMANIP_TEST_PROGRAM", "/nonexistent/tool", 1);
  try {
    ChildProcess p(ExternalProgram{"tool", "BIMANIP_TEST_PROGRAM", "tool-pkg"}, {}, false);
    FAIL() << "started a program that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'/nonexistent/tool' not found: install Debian's tool-pkg"));
    EXPECT_THAT(e.what(), HasSubstr("BIMANIP_TEST_PROGRAM"));
  }
  unsetenv("BIMANIP_TEST_PROGRAM");
}

TEST(ChildProcess, AFailureSaysHowItEndedAndWhatItPrinted) {
  ChildProcess ok(ExternalProgram{"sh", "", ""}, {"-c", "echo fine"}, false);
  EXPECT_EQ(ok.wait(), "");
  ChildProcess bad(ExternalProgram{"sh", "", ""},
                   {"-c", "echo first; echo second >&2; echo last; exit 3"}, false);
  EXPECT_EQ(bad.wait(), "sh exited with 3: first | second | last");
  EXPECT_EQ(bad.wait(), "sh exited with 3: first | second | last");  // asked again: the same
}

TEST(ChildProcess, WritingToAProgramThatExitedFailsWithoutSigpipe) {
  ChildProcess p(ExternalProgram{"sh", "", ""}, {"-c", "exit 0"}, true);
  const std::vector<char> block(1 << 20, 'x');
  bool written = true;
  for (int i = 0; i < 64 && written; ++i) written = p.write(block.data(), block.size());
  EXPECT_FALSE(written);  // and this process is still here to say so
  EXPECT_EQ(p.wait(), "");
}

TEST(ChildProcess, ItsInputIsThePipe) {
  ChildProcess p(ExternalProgram{"sh", "", ""}, {"-c", "test \"$(cat)\" = hello"}, true);
  ASSERT_TRUE(p.write("hello", 5));
  EXPECT_EQ(p.wait(), "");
}

}  // namespace
}  // namespace bimanip::app
