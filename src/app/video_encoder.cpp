#include "app/video_encoder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace bimanip::app {

VideoEncoder::VideoEncoder(const std::string& path, const VideoFormat& format)
    : path_(path), format_(format) {
  if (format.width < 2 || format.height < 2 || format.width % 2 != 0 || format.height % 2 != 0 ||
      format.fps < 1)
    throw std::invalid_argument("video: " + std::to_string(format.width) + "x" +
                                std::to_string(format.height) + " at " +
                                std::to_string(format.fps) +
                                " fps: the size must be even and at least 2x2, the rate positive");
  // ffmpeg would say so only once it has frames; a run should not go 30 s for nothing.
  const bool existed = std::filesystem::exists(path);
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write the video '" + path + "': " + std::strerror(errno));
  close(fd);
  const std::vector<std::string> args{
      "-hide_banner", "-loglevel", "error", "-y",
      // The input: raw RGB frames on stdin at the video's rate.
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size",
      std::to_string(format.width) + "x" + std::to_string(format.height), "-framerate",
      std::to_string(format.fps), "-i", "pipe:0",
      // H.264 in the 4:2:0 that every player decodes, fast to encode (the run goes on meanwhile);
      // the index at the front, so a browser plays it before it has all of it.
      "-an", "-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p",
      "-movflags", "+faststart", "-f", "mp4", path};
  try {
    ffmpeg_ = std::make_unique<ChildProcess>(ExternalProgram{"ffmpeg", "BIMANIP_FFMPEG", "ffmpeg"},
                                             args, true);
  } catch (const std::runtime_error&) {
    if (!existed) std::filesystem::remove(path);  // no empty file left for a video never begun
    throw;
  }
}

VideoEncoder::~VideoEncoder() { finish(); }

bool VideoEncoder::add_frame(std::span<const std::uint8_t> rgb) {
  if (!ffmpeg_ || !error_.empty()) return false;
  const std::size_t size = static_cast<std::size_t>(format_.width) * format_.height * 3;
  if (rgb.size() != size)
    throw std::invalid_argument("video frame of " + std::to_string(rgb.size()) +
                                " bytes, expected " + std::to_string(size));
  if (ffmpeg_->write(rgb.data(), rgb.size())) {
    ++frames_;
    return true;
  }
  error_ = ffmpeg_->wait();
  if (error_.empty()) error_ = "ffmpeg stopped reading frames";
  return false;
}

const std::string& VideoEncoder::finish() {
  if (!ffmpeg_) return error_;
  const std::string ended = ffmpeg_->wait();
  ffmpeg_.reset();
  if (error_.empty()) error_ = ended;
  if (error_.empty() && frames_ == 0) error_ = "no frames";
  if (!error_.empty()) error_ = "video '" + path_ + "': " + error_;
  return error_;
}

}  // namespace bimanip::app
