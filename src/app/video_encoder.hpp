#pragma once
// An H.264 video written from raw RGB frames by Debian's ffmpeg, a child process fed through a
// pipe: it encodes on another core while the caller goes on. A failure of ffmpeg (a full disk,
// a killed process) ends the video, never the caller: add_frame() returns false and error() says
// what ffmpeg said.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "app/child_process.hpp"

namespace bimanip::app {

struct VideoFormat {
  int width = 0, height = 0;  // even (yuv420p halves both)
  int fps = 25;
};

class VideoEncoder {
 public:
  // Checks that `path` can be written and starts ffmpeg (BIMANIP_FFMPEG, else ffmpeg on PATH);
  // throws std::invalid_argument for a bad format, std::runtime_error naming the path or the
  // missing program.
  VideoEncoder(const std::string& path, const VideoFormat& format);
  ~VideoEncoder();  // finish()
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, width x height x 3 bytes, top row first. False (the frame dropped) once the video
  // has failed.
  bool add_frame(std::span<const std::uint8_t> rgb);
  // Ends the stream: ffmpeg writes the file's index, so the frames so far make a playable file.
  // Returns error().
  const std::string& finish();

  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] int frames() const { return frames_; }
  [[nodiscard]] const VideoFormat& format() const { return format_; }

 private:
  std::string path_;
  VideoFormat format_;
  std::unique_ptr<ChildProcess> ffmpeg_;
  std::string error_;
  int frames_ = 0;
};

}  // namespace bimanip::app
