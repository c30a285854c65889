#include "app/run_video.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::app {
namespace {

// The close-up inset: 3/8 of the frame's width, 4:3, bottom middle (over the post, between the
// arms' bases); at 640x360 the cube is about 30 px across in it, its stickers 9 px.
constexpr int kInsetMargin = 6;
constexpr int kBorder = 2;

int even(double v) { return 2 * static_cast<int>(v / 2); }

VideoFormat video_format(const RunVideoOptions& o) {
  if (o.width > 640 || o.height > 480 || o.width < 64 || o.height < 48)
    throw std::invalid_argument(
        fmt::format("--video-size {}x{}: from 64x48 to 640x480 (the cameras' off-screen buffer)",
                    o.width, o.height));
  return {o.width, o.height, RunVideo::kFps};
}

double checked_speed(double speed) {
  if (!(speed > 0.0))
    throw std::invalid_argument("--video-speed must be positive (sim seconds per video second)");
  return speed;
}

// `inset` into `frame` (`width` wide) at column x, row y, with a white border around it.
void paste(std::vector<std::uint8_t>& frame, int width, const effector::Image& inset, int x,
           int y) {
  for (int r = y - kBorder; r < y + inset.height + kBorder; ++r)
    std::memset(frame.data() + (static_cast<std::size_t>(r) * width + x - kBorder) * 3, 255,
                static_cast<std::size_t>(inset.width + 2 * kBorder) * 3);
  const std::size_t row = static_cast<std::size_t>(inset.width) * 3;
  for (int r = 0; r < inset.height; ++r)
    std::memcpy(frame.data() + (static_cast<std::size_t>(y + r) * width + x) * 3,
                inset.rgb.data() + r * row, row);
}

}  // namespace

RunVideo::RunVideo(sim::SimCell& cell, const RunVideoOptions& options)
    : cell_(cell),
      options_(options),
      encoder_(options.path, video_format(options)),
      period_s_(checked_speed(options.speed) / kFps) {}

void RunVideo::sample(const std::string& caption) {
  if (next_s_ < 0) next_s_ = cell_.time_s();  // the first frame: the run's first step
  // Half a servo step early: frame n is the first step at or after n * period.
  if (!error_.empty() || !encoder_.error().empty() ||
      cell_.time_s() < next_s_ - 0.5 * cell_.servo_period_s())
    return;  // a failed video renders no more
  next_s_ += period_s_;
  frame(caption);
}

void RunVideo::frame(const std::string& caption) {
  const int w = options_.width, h = options_.height;
  try {
    effector::Image main = cell_.render("cell", w, h, caption);
    const int iw = even(0.375 * w), ih = even(0.75 * iw);
    const effector::Image inset = cell_.render("closeup", iw, ih);
    paste(main.rgb, w, inset, (w - iw) / 2, h - ih - kInsetMargin);
    encoder_.add_frame(main.rgb);
  } catch (const std::exception& e) {
    error_ = std::string("rendering failed: ") + e.what();
  }
}

nlohmann::json RunVideo::finish() {
  std::string error = encoder_.finish();
  if (error.empty()) error = error_;
  nlohmann::json j = {{"path", options_.path},
                      {"frames", encoder_.frames()},
                      {"fps", kFps},
                      {"speed", options_.speed},
                      {"width", options_.width},
                      {"height", options_.height},
                      {"duration_s", static_cast<double>(encoder_.frames()) / kFps}};
  if (!error.empty()) j["error"] = error;
  return j;
}

std::string RunVideo::describe(const nlohmann::json& record) {
  if (record.contains("error"))
    return fmt::format("video:     FAILED after {} frames: {}", record["frames"].get<int>(),
                       record["error"].get<std::string>());
  return fmt::format("video:     {}: {} frames, {:.1f} s of video at {:g} sim s per video s",
                     record["path"].get<std::string>(), record["frames"].get<int>(),
                     record["duration_s"].get<double>(), record["speed"].get<double>());
}

}  // namespace bimanip::app
