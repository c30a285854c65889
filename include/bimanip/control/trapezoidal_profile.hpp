#pragma once
// Time-optimal rest-to-rest motion over a distance under velocity and acceleration limits
// (trapezoidal velocity, triangular when the distance is too short to cruise), optionally
// stretched to a longer duration so that several axes finish together.

namespace bimanip::control {

struct ProfileSample {
  double s = 0.0;  // distance covered
  double v = 0.0;
  double a = 0.0;
};

class TrapezoidalProfile {
 public:
  TrapezoidalProfile() = default;
  // Throws std::invalid_argument if distance < 0 or a limit is not positive.
  TrapezoidalProfile(double distance, double max_velocity, double max_acceleration);
  // The same motion stretched to `duration` (>= the time-optimal one) at the same acceleration.
  [[nodiscard]] TrapezoidalProfile stretched(double duration) const;

  [[nodiscard]] double duration() const { return 2 * t_accel_ + t_cruise_; }
  [[nodiscard]] double distance() const { return distance_; }
  [[nodiscard]] double peak_velocity() const { return v_peak_; }
  [[nodiscard]] ProfileSample sample(double t) const;

 private:
  double distance_ = 0.0;
  double a_ = 1.0;
  double v_peak_ = 0.0;
  double t_accel_ = 0.0;
  double t_cruise_ = 0.0;
};

}  // namespace bimanip::control
