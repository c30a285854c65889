#include "app/run_recording.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "bimanip/vision/image_conversion.hpp"

namespace bimanip::app {
namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  return out;
}

}  // namespace

RunRecording::RunRecording(const std::filesystem::path& dir, sim::SimCell& cell)
    : dir_(dir),
      cell_(&cell),
      qpos_(open_for_writing(dir / "qpos.csv")),
      cube_(open_for_writing(dir / "cube.csv")),
      images_(open_for_writing(dir / "images.jsonl")) {
  open_for_writing(dir / "cell.xml") << cell.mjcf();
  std::filesystem::create_directories(dir / "images");
  qpos_ << "t_s";
  for (const std::string& name : cell.qpos_names()) qpos_ << ',' << name;
  qpos_ << '\n';
  cube_ << "t_s,turning_face,facelets\n";
  next_frame_s_ = cell.time_s();
  frame();
}

void RunRecording::step() {
  cell_->step();
  // Half a servo period of slack: sim time is a sum of periods, never exactly on a frame.
  if (cell_->time_s() + 0.5 * cell_->servo_period_s() >= next_frame_s_) frame();
}

void RunRecording::frame() {
  const double t = cell_->time_s();
  next_frame_s_ += 1.0 / kFrameRateHz;
  std::string row = fmt::format("{:.3f}", t);
  for (const double q : cell_->qpos()) row += fmt::format(",{:.5f}", q);
  qpos_ << row << '\n';
  const sim::CubeTruth truth = cell_->cube_truth();
  const std::string cube = fmt::format(
      "{},{}", truth.turning_face < 0 ? '-' : "URFDLB"[truth.turning_face], truth.shown_facelets);
  if (cube != last_cube_) cube_ << fmt::format("{:.3f},{}\n", t, cube);
  last_cube_ = cube;
}

std::string RunRecording::stage() {
  if (log_ == nullptr) return stage_;
  const std::vector<std::string>& lines = log_->lines();
  for (; log_seen_ < lines.size(); ++log_seen_) {
    const std::string& line = lines[log_seen_];
    if (line.find("\"event\":\"stage\"") == std::string::npos) continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.value("process", "") == "mp") stage_ = j.value("stage", stage_);
  }
  return stage_;
}

effector::Image RunRecording::capture(std::string_view camera, effector::CameraInfo* info_out) {
  effector::Image image = cell_->capture(camera, info_out);
  const std::string file = fmt::format("images/{:04d}-{}.png", ++image_count_, camera);
  // Fast compression: a 640x480 render in about 10 ms, at 1.5x the size of the best.
  if (!cv::imwrite((dir_ / file).string(), vision::to_bgr(image), {cv::IMWRITE_PNG_COMPRESSION, 1}))
    throw std::runtime_error("cannot write '" + (dir_ / file).string() + "'");
  images_ << nlohmann::json{{"t_s", std::round(cell_->time_s() * 1e6) / 1e6},
                            {"camera", camera},
                            {"file", file},
                            {"stage", stage()}}
                 .dump()
          << '\n'
          << std::flush;
  last_image_[std::string(camera)] = file;
  return image;
}

std::string RunRecording::last_image(const std::string& camera) const {
  const auto it = last_image_.find(camera);
  return it == last_image_.end() ? "" : it->second;
}

void RunRecording::flush() {
  qpos_.flush();
  cube_.flush();
  images_.flush();
}

}  // namespace bimanip::app
