#include "bimanip/control/gripper_controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace bimanip::control {

GripperController::GripperController(robot::GripperModel model, double speed_mps,
                                     double fast_speed_mps)
    : model_(model),
      speed_(speed_mps),
      fast_speed_(fast_speed_mps),
      width_cmd_(model.max_width_m),
      target_(model.max_width_m),
      force_(0.5 * model.max_force_n),
      measured_(model.max_width_m) {
  if (!(speed_mps > 0 && fast_speed_mps >= speed_mps))
    throw std::invalid_argument("gripper controller: speeds must be > 0, the fast one not slower");
}

void GripperController::reset(double measured_width_m) {
  width_cmd_ = target_ = std::clamp(measured_width_m, model_.min_width_m, model_.max_width_m);
  measured_ = measured_width_m;
  closing_ = false;
}

void GripperController::open(double width_m, bool fast) {
  if (!(width_m >= model_.min_width_m && width_m <= model_.max_width_m)) {
    throw std::invalid_argument(
        fmt::format("gripper: width {:.4f} m is outside the jaw range [{:.3f}, {:.3f}] m", width_m,
                    model_.min_width_m, model_.max_width_m));
  }
  // After a close the reference is past the object (and the travel's stop): opening starts from
  // where the jaws are, not narrower.
  if (closing_)
    width_cmd_ =
        std::max(width_cmd_, std::clamp(measured_, model_.min_width_m, model_.max_width_m));
  target_ = width_m;
  closing_ = false;
  fast_open_ = fast;
}

void GripperController::close(double grip_force_n, double fast_until_m) {
  if (!(grip_force_n > 0 && grip_force_n <= model_.max_force_n)) {
    throw std::invalid_argument(fmt::format("gripper: grip force {:.1f} N is outside (0, {:.1f}] N",
                                            grip_force_n, model_.max_force_n));
  }
  // The reference runs past the travel's closed end, so that the driver's force limit, not its
  // servo stiffness, sets the squeeze whatever the object's width.
  target_ = 0.0;
  force_ = grip_force_n;
  fast_until_ = fast_until_m;
  closing_ = true;
}

void GripperController::update(double dt) {
  const bool fast = closing_ ? fast_until_ > 0 && width_cmd_ > fast_until_ : fast_open_;
  const double step = (fast ? fast_speed_ : speed_) * dt;
  width_cmd_ += std::clamp(target_ - width_cmd_, -step, step);
}

}  // namespace bimanip::control
