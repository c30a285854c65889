// Frames piped to ffmpeg come back from ffprobe and ffmpeg as an H.264 video of them; a path
// that cannot be written is named at once; ffmpeg failing ends the video with its message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "app/media_checks.hpp"
#include "app/video_encoder.hpp"

namespace bimanip::app {
namespace {

using ::testing::HasSubstr;

// A white 16x16 square on grey at column 4 * n: where frame n's square is tells it apart.
std::vector<std::uint8_t> frame(int n, int width, int height) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3, 60);
  for (int y = 16; y < 32; ++y)
    for (int x = 4 * n; x < 4 * n + 16; ++x)
      for (int c = 0; c < 3; ++c) rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] = 255;
  return rgb;
}

// Mean column of the bright pixels.
double bright_column(const std::vector<std::uint8_t>& rgb, int width) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    if (rgb[i] > 200) {
      sum += static_cast<double>((i / 3) % width);
      ++n;
    }
  return n > 0 ? sum / n : -1;
}

TEST(VideoEncoder, WritesAnH264VideoOfTheFrames) {
  const std::string path = testing::TempDir() + "encoder.mp4";
  {
    VideoEncoder v(path, {96, 64, 25});
    for (int n = 0; n < 20; ++n) ASSERT_TRUE(v.add_frame(frame(n, 96, 64))) << v.error();
    EXPECT_EQ(v.finish(), "");
    EXPECT_EQ(v.frames(), 20);
  }
  const test::VideoProbe p = test::probe_video(path);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pix_fmt, "yuv420p");
  EXPECT_EQ(p.width, 96);
  EXPECT_EQ(p.height, 64);
  EXPECT_EQ(p.frames, 20);
  EXPECT_NEAR(p.duration_s, 0.8, 0.05);
  // Frame 10 is the tenth frame given: its square stands at column 40..55.
  const auto f10 = test::video_frame(path, 10);
  ASSERT_EQ(f10.size(), 96u * 64u * 3u);
  EXPECT_NEAR(bright_column(f10, 96), 47.5, 1.5);
}

TEST(VideoEncoder, APathThatCannotBeWrittenIsNamedAtOnce) {
  try {
    VideoEncoder v("/nonexistent-dir/run.mp4", {96, 64, 25});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write the video '/nonexistent-dir/run.mp4'"));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
  }
  EXPECT_THROW(VideoEncoder(testing::TempDir() + "odd.mp4", {95, 64, 25}), std::invalid_argument);
}

TEST(VideoEncoder, AMissingFfmpegIsNamed) {
  std::filesystem::remove(testing::TempDir() + "none.mp4");
  setenv("BIMANIP_FFMPEG", "/nonexistent/ffmpeg", 1);
  try {
    VideoEncoder v(testing::TempDir() + "none.mp4", {96, 64, 25});
    ADD_FAILURE() << "started an ffmpeg that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("install Debian's ffmpeg"));
  }
  EXPECT_FALSE(std::filesystem::exists(testing::TempDir() + "none.mp4"));  // nothing left
  unsetenv("BIMANIP_FFMPEG");
}

// A full disk: ffmpeg fails, the frames are refused from then on, and the error says what
// ffmpeg said.
TEST(VideoEncoder, FfmpegFailingEndsTheVideoWithItsMessage) {
  VideoEncoder v("/dev/full", {96, 64, 25});
  for (int n = 0; n < 20; ++n) v.add_frame(frame(n, 96, 64));
  const std::string error = v.finish();
  EXPECT_THAT(error, HasSubstr("video '/dev/full': ffmpeg exited with"));
  EXPECT_THAT(error, HasSubstr("No space left on device"));
  EXPECT_FALSE(v.add_frame(frame(0, 96, 64)));
}

}  // namespace
}  // namespace bimanip::app
