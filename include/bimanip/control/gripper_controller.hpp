#pragma once
// Gripper width and force control: opening to a width, or closing with a grip-force set-point
// (the width reference runs past the object and the travel's closed end, and the driver's force
// limit sets the squeeze). The width reference moves at a bounded speed so the jaws meet the object
// gently; a close told the object's width runs fast down to a margin above it, and an opening
// that lets go or moves empty jaws may run fast throughout.

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::control {

class GripperController {
 public:
  explicit GripperController(robot::GripperModel model, double speed_mps = 0.05,
                             double fast_speed_mps = 0.15);

  void reset(double measured_width_m);
  // Throws naming the width if outside the jaw range. `fast`: the reference moves at the fast
  // speed, for jaws that hold nothing or let go (nothing to meet gently).
  void open(double width_m, bool fast = false);
  // Throws if the force is not in (0, max_force]. Above `fast_until_m` (the object's width plus a
  // margin; 0: unknown) the reference moves at the fast speed, below it at the gentle one.
  void close(double grip_force_n, double fast_until_m = 0.0);

  // The jaws' measured width, each servo period before update(): an opening after a close starts
  // from it, so the squeeze ends at once instead of after the reference's run back from past the
  // object.
  void measure(double width_m) { measured_ = width_m; }
  // One servo period: the width reference and force limit to send.
  void update(double dt);
  [[nodiscard]] double width_command() const { return width_cmd_; }
  [[nodiscard]] double force_limit() const { return force_; }
  [[nodiscard]] double target_width() const { return target_; }
  [[nodiscard]] bool closing() const { return closing_; }
  [[nodiscard]] bool reference_settled() const { return width_cmd_ == target_; }
  [[nodiscard]] const robot::GripperModel& model() const { return model_; }

 private:
  robot::GripperModel model_;
  double speed_;
  double fast_speed_;
  double fast_until_ = 0.0;
  bool fast_open_ = false;
  double width_cmd_;
  double target_;
  double force_;
  double measured_;
  bool closing_ = false;
};

}  // namespace bimanip::control
