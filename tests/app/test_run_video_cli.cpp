// `bimanip run --video`: a short run (its sim-time budget ends it, failed) leaves a playable
// H.264 video of its sim time at the chosen speed, read back by ffprobe and ffmpeg; watching does
// not change the run; a failed video, and a missing gnuplot, keep the run's other outputs; a
// missing ffmpeg or an unwritable file is an error before the run starts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli_runner.hpp"
#include "app/media_checks.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Per process: the work trees on one machine share the temporary directory.
fs::path fresh_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("bimanip-video-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The run is the same watched or not: the video renders no image the run reads and draws no
// noise from its cameras.
TEST(RunVideoCli, AShortRunGivesAPlayableVideoOfItsSimTimeAndTheSameRun) {
  const auto dir = fresh_dir("speed1");
  const std::string video = (dir / "run.mp4").string();
  const auto r =
      run_cli("run --moves R --max-sim-time 4 --video " + video + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 3) << r.out;  // the budget ends it: the video is finalized all the same
  const nlohmann::json s = read_json(dir / "summary.json");
  const auto& v = s["video"];
  EXPECT_FALSE(v.contains("error")) << v.dump();
  EXPECT_THAT(r.out, HasSubstr("video:     " + video + ": " +
                               std::to_string(v["frames"].get<int>()) + " frames"));
  const double sim_s = s["sim_time_s"].get<double>();
  const VideoProbe p = probe_video(video);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pix_fmt, "yuv420p");
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 360);
  EXPECT_EQ(p.frames, v["frames"].get<int>());
  EXPECT_NEAR(p.frames, sim_s * 25, 2.0);  // 25 frames per sim second
  EXPECT_NEAR(p.duration_s, p.frames / 25.0, 0.05);
  // Not blank, and not a still: the arms go to their viewing poses in the first seconds.
  const auto first = video_frame(video, 0), middle = video_frame(video, 50),
             last = video_frame(video, p.frames - 1);
  ASSERT_EQ(middle.size(), 640u * 360u * 3u);
  EXPECT_GT(pixel_variance(middle), 200.0);
  EXPECT_GT(mean_abs_difference(first, last), 1.0);
  // The summary's picture is drawn for a run with no turn too.
  EXPECT_EQ(png_size((dir / "summary.png").string()), std::make_pair(900, 1000));

  const auto plain = fresh_dir("unwatched");
  EXPECT_EQ(run_cli("run --moves R --max-sim-time 4 --out " + plain.string()).exit_code, 3);
  EXPECT_EQ(read_text(plain / "events.jsonl"), read_text(dir / "events.jsonl"));
  EXPECT_EQ(read_text(plain / "wrench.csv"), read_text(dir / "wrench.csv"));
}

TEST(RunVideoCli, SpeedIsSimSecondsPerVideoSecond) {
  const auto dir = fresh_dir("speed4");
  const std::string video = (dir / "run.mp4").string();
  const auto r = run_cli("run --moves R --max-sim-time 4 --video " + video +
                         " --video-speed 4 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 3) << r.out;
  const double sim_s = read_json(dir / "summary.json")["sim_time_s"].get<double>();
  const VideoProbe p = probe_video(video);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_NEAR(p.frames, sim_s * 25 / 4, 1.5);
  EXPECT_NEAR(p.duration_s, sim_s / 4, 0.1);
}

// ffmpeg fails (a full disk): the run goes on and keeps its outputs, the summary and the
// `video:` line say why; without gnuplot the summary's picture is a warning, not a failure.
TEST(RunVideoCli, AFailedVideoAndAMissingGnuplotKeepTheRunsOutputs) {
  const auto dir = fresh_dir("failed");
  setenv("BIMANIP_GNUPLOT", "/nonexistent/gnuplot", 1);
  const auto r = run_cli("run --moves R --max-sim-time 1 --video /dev/full --out " + dir.string());
  unsetenv("BIMANIP_GNUPLOT");
  EXPECT_EQ(r.exit_code, 3) << r.out;  // the budget's verdict, as without the video
  EXPECT_THAT(r.out, HasSubstr("video:     FAILED after"));
  EXPECT_THAT(r.out, HasSubstr("No space left on device"));
  EXPECT_THAT(r.out, HasSubstr("warning:   no summary.png: '/nonexistent/gnuplot' not found: "
                               "install Debian's gnuplot-nox"));
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_THAT(s["video"]["error"].get<std::string>(), HasSubstr("ffmpeg exited with"));
  EXPECT_EQ(s["failure"]["guard"], "budget");
  EXPECT_GT(read_text(dir / "events.jsonl").size(), 100u);
  EXPECT_FALSE(fs::exists(dir / "summary.png"));
}

TEST(RunVideoCli, AMissingFfmpegOrAnUnwritableFileIsAnErrorBeforeTheRun) {
  const auto dir = fresh_dir("refused");
  setenv("BIMANIP_FFMPEG", "/nonexistent/ffmpeg", 1);
  const auto r =
      run_cli("run --moves R --video " + (dir / "run.mp4").string() + " --out " + dir.string());
  unsetenv("BIMANIP_FFMPEG");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("error: '/nonexistent/ffmpeg' not found: install Debian's ffmpeg"));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "run.mp4"));
  const auto u = run_cli("run --moves R --video /nonexistent-dir/run.mp4 --out " + dir.string());
  EXPECT_EQ(u.exit_code, 1) << u.out;
  EXPECT_THAT(u.out, HasSubstr("error: cannot write the video '/nonexistent-dir/run.mp4': No such "
                               "file or directory"));
}

}  // namespace
}  // namespace bimanip::test
