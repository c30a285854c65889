#include "bimanip/control/trapezoidal_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bimanip::control {

TrapezoidalProfile::TrapezoidalProfile(double distance, double max_velocity,
                                       double max_acceleration)
    : distance_(distance), a_(max_acceleration) {
  if (!(distance >= 0.0) || !std::isfinite(distance)) {
    throw std::invalid_argument("trapezoidal profile: distance must be finite and >= 0, got " +
                                std::to_string(distance));
  }
  if (!(max_velocity > 0.0) || !(max_acceleration > 0.0)) {
    throw std::invalid_argument(
        "trapezoidal profile: velocity and acceleration limits must be > 0");
  }
  // Cruise if the distance allows reaching the velocity limit, else a triangle.
  v_peak_ = std::min(max_velocity, std::sqrt(distance * max_acceleration));
  t_accel_ = v_peak_ / a_;
  t_cruise_ = v_peak_ > 0.0 ? (distance - v_peak_ * t_accel_) / v_peak_ : 0.0;
  t_cruise_ = std::max(0.0, t_cruise_);
}

TrapezoidalProfile TrapezoidalProfile::stretched(double T) const {
  if (T <= duration() || distance_ == 0.0) return *this;
  // T = d / v + v / a  =>  v^2 - a T v + a d = 0; the smaller root keeps 2 t_accel <= T.
  TrapezoidalProfile p = *this;
  const double disc = std::max(0.0, a_ * a_ * T * T - 4.0 * a_ * distance_);
  p.v_peak_ = 0.5 * (a_ * T - std::sqrt(disc));
  p.t_accel_ = p.v_peak_ / a_;
  p.t_cruise_ = std::max(0.0, T - 2.0 * p.t_accel_);
  return p;
}

ProfileSample TrapezoidalProfile::sample(double t) const {
  if (t <= 0.0 || distance_ == 0.0) return {0.0, 0.0, 0.0};
  const double T = duration();
  if (t >= T) return {distance_, 0.0, 0.0};
  if (t < t_accel_) return {0.5 * a_ * t * t, a_ * t, a_};
  const double s_accel = 0.5 * a_ * t_accel_ * t_accel_;
  if (t < t_accel_ + t_cruise_) return {s_accel + v_peak_ * (t - t_accel_), v_peak_, 0.0};
  const double r = T - t;  // time left in the deceleration
  return {distance_ - 0.5 * a_ * r * r, a_ * r, -a_};
}

}  // namespace bimanip::control
