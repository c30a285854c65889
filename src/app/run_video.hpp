#pragma once
// The run's video (`bimanip run --video FILE.mp4`): the MJCF's `cell` camera (both arms whole,
// the cube between them) with the `closeup` camera inset (the cube large enough to read its
// stickers) and a caption (sim time, stage), one frame each `speed` / 25 s of sim time, encoded
// by ffmpeg (app/video_encoder.hpp) while the run goes on. Rendering and encoding failures end
// the video, never the run.

#include <nlohmann/json.hpp>
#include <string>

#include "app/video_encoder.hpp"

namespace bimanip::sim {
class SimCell;
}

namespace bimanip::app {

struct RunVideoOptions {
  std::string path;
  double speed = 1.0;  // sim seconds per second of video
  // Even, at most the cameras' 640x480 off-screen buffer; the close-up inset is 3/8 as wide.
  int width = 640, height = 360;
};

class RunVideo {
 public:
  static constexpr int kFps = 25;
  // Starts ffmpeg; throws std::runtime_error if it cannot (missing, the file not writable) and
  // std::invalid_argument for a speed that is not positive.
  RunVideo(sim::SimCell& cell, const RunVideoOptions& options);

  // Called at every servo step: renders a frame when its sim time has come.
  void sample(const std::string& caption);
  // Ends the file (also after a failed run) and returns what the summary records: path, frames,
  // fps, speed, size, duration, and `error` if the video failed.
  nlohmann::json finish();
  // finish()'s record as the run's `video:` line.
  static std::string describe(const nlohmann::json& record);

 private:
  void frame(const std::string& caption);

  sim::SimCell& cell_;
  RunVideoOptions options_;
  VideoEncoder encoder_;
  double period_s_;
  double next_s_ = -1.0;  // sim time of the next frame (at the first sample: its time)
  std::string error_;     // rendering's (the encoder keeps its own)
};

}  // namespace bimanip::app
