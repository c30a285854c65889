#pragma once
// What a video or a PNG holds, read back by ffprobe and ffmpeg (Debian's ffmpeg, as the command
// writes them) and by the PNG header: for tests of the run's video and plots.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace bimanip::test {

// Everything `command` prints on stdout.
inline std::string command_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 65536> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  pclose(pipe);
  return out;
}

struct VideoProbe {
  std::string codec, pix_fmt;
  int width = 0, height = 0;
  int frames = 0;  // decoded, not the container's claim
  double duration_s = 0.0;
};

inline VideoProbe probe_video(const std::string& path) {
  const auto j = nlohmann::json::parse(
      command_output("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                     "stream=codec_name,pix_fmt,width,height,nb_read_frames -show_entries "
                     "format=duration -of json '" +
                     path + "'"),
      nullptr, false);
  VideoProbe p;
  if (!j.is_object() || !j.contains("streams") || j["streams"].empty()) return p;
  const auto& s = j["streams"][0];
  p.codec = s.value("codec_name", "");
  p.pix_fmt = s.value("pix_fmt", "");
  p.width = s.value("width", 0);
  p.height = s.value("height", 0);
  p.frames = std::stoi(s.value("nb_read_frames", "0"));
  p.duration_s = std::stod(j["format"].value("duration", "0"));
  return p;
}

// Frame n of the video decoded to RGB (width x height x 3), empty if there is none.
inline std::vector<std::uint8_t> video_frame(const std::string& path, int n) {
  const std::string raw =
      command_output("ffmpeg -v error -i '" + path + "' -vf 'select=eq(n\\," + std::to_string(n) +
                     ")' -vframes 1 -f rawvideo -pix_fmt rgb24 -");
  return {raw.begin(), raw.end()};
}

inline double pixel_variance(const std::vector<std::uint8_t>& rgb) {
  double sum = 0, sq = 0;
  for (const std::uint8_t v : rgb) {
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(rgb.size());
  return rgb.empty() ? 0.0 : sq / n - (sum / n) * (sum / n);
}

inline double mean_abs_difference(const std::vector<std::uint8_t>& a,
                                  const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size() || a.empty()) return -1.0;
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(static_cast<int>(a[i]) - b[i]);
  return d / static_cast<double>(a.size());
}

// PNG width and height from the IHDR chunk; {0, 0} if the file is not a PNG.
inline std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(sig, sig + 8, h) || std::string(h + 12, h + 16) != "IHDR") return {0, 0};
  auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

// A PNG decoded to RGB by ffmpeg (empty if it cannot be read).
inline std::vector<std::uint8_t> png_pixels(const std::string& path) {
  const std::string raw =
      command_output("ffmpeg -v error -i '" + path + "' -f rawvideo -pix_fmt rgb24 -");
  return {raw.begin(), raw.end()};
}

// Pixels within `tolerance` of the colour in every channel (a plotted series' colour).
inline int count_colour(const std::vector<std::uint8_t>& rgb, std::array<int, 3> colour,
                        int tolerance = 40) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    n += std::abs(rgb[i] - colour[0]) <= tolerance &&
                 std::abs(rgb[i + 1] - colour[1]) <= tolerance &&
                 std::abs(rgb[i + 2] - colour[2]) <= tolerance
             ? 1
             : 0;
  return n;
}

}  // namespace bimanip::test
