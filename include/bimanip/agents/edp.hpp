#pragma once
// EDP, the effector driver process: owns the cell's hardware and its control programs
// (skill::library::CellIo) and is the only process that steps them. Other processes read sensors
// through CellIo (ECP) or ask it for images (VSP); a sampler sees every servo step (F/T traces).

#include <functional>
#include <string_view>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::agents {

class Edp {
 public:
  using Sampler = std::function<void(const effector::CellHardware&)>;

  explicit Edp(skill::library::CellIo& io) : io_(&io) {}

  // Runs the control programs and the cell for `servo_steps` servo periods.
  void advance(int servo_steps);
  effector::Image capture(std::string_view camera, effector::CameraInfo* info) {
    return io_->capture(camera, info);
  }
  void set_sampler(Sampler sampler) { sampler_ = std::move(sampler); }

  [[nodiscard]] double time_s() const { return io_->hardware().time_s(); }
  [[nodiscard]] double servo_period_s() const { return io_->servo_period_s(); }
  [[nodiscard]] long long servo_steps() const { return steps_; }

 private:
  skill::library::CellIo* io_;
  Sampler sampler_;
  long long steps_ = 0;
};

}  // namespace bimanip::agents
