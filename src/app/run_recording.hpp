#pragma once
// What a replay of `bimanip run` needs beside its events, wrench and summary (`bimanip view`
// reads it all): the cell's MJCF as simulated (cell.xml), MuJoCo's qpos at 25 Hz of sim time
// (qpos.csv), the cube's stickers and its free layer whenever they change (cube.csv: the sim
// repaints the stickers at each locked quarter and moves the turning layer's geoms onto its
// rotor, which qpos does not say), and every camera image the run takes (images/N-<camera>.png,
// indexed in images.jsonl with its sim time and the MP's stage then). Replay and diagnosis data
// only, like truth.csv: no process reads it. A CellHardware in front of the SimCell, so every step
// and capture of the run passes through it and no process knows it records.

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "bimanip/agents/event_log.hpp"
#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::app {

class RunRecording final : public effector::CellHardware {
 public:
  static constexpr double kFrameRateHz = 25.0;

  // Writes cell.xml and the first frame; throws std::runtime_error naming a file it cannot write.
  RunRecording(const std::filesystem::path& dir, sim::SimCell& cell);

  // The images' stages: the last "stage" event of the MP in `log`.
  void follow(const agents::EventLog& log) { log_ = &log; }
  // The last image of `camera`, relative to the run directory ("" if none yet).
  [[nodiscard]] std::string last_image(const std::string& camera) const;
  void flush();

  [[nodiscard]] double servo_period_s() const override { return cell_->servo_period_s(); }
  [[nodiscard]] double time_s() const override { return cell_->time_s(); }
  [[nodiscard]] const effector::ArmSensors& read(effector::Arm arm) const override {
    return cell_->read(arm);
  }
  void write(effector::Arm arm, const effector::ArmCommand& command) override {
    cell_->write(arm, command);
  }
  void step() override;
  [[nodiscard]] std::vector<effector::CameraInfo> cameras() const override {
    return cell_->cameras();
  }
  effector::Image capture(std::string_view camera,
                          effector::CameraInfo* info_out = nullptr) override;

 private:
  void frame();
  [[nodiscard]] std::string stage();

  std::filesystem::path dir_;
  sim::SimCell* cell_;
  std::ofstream qpos_, cube_, images_;
  double next_frame_s_ = 0.0;
  std::string last_cube_;  // cube.csv's last row but its time
  const agents::EventLog* log_ = nullptr;
  std::size_t log_seen_ = 0;  // log lines already searched for stages
  std::string stage_;
  int image_count_ = 0;
  std::map<std::string, std::string, std::less<>> last_image_;  // camera -> file
};

}  // namespace bimanip::app
