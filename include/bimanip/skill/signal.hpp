#pragma once
// The continuous state X of a hybrid automaton: named, typed signals (sensor readings, commanded
// and measured poses, forces, timers, skill variables) stored flat in one buffer of doubles.
// SignalSpace is the declaration (shared by every automaton of a task); State holds the values.
// A Signal<T> handle is typed, so a guard on a force cannot read a pose by mistake.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bimanip::skill {

enum class SignalType : std::uint8_t { Real, Bool, Vec3, Pose };
// Who writes a signal. Sensor, Parameter and Engine signals are written outside the automata;
// Internal ones must be written by some flow or reset (checked when a task is built).
enum class SignalOrigin : std::uint8_t { Sensor, Parameter, Engine, Internal };

std::string_view to_string(SignalType type);
std::string_view to_string(SignalOrigin origin);

struct SignalInfo {
  std::string name;
  SignalType type = SignalType::Real;
  std::string unit;
  SignalOrigin origin = SignalOrigin::Internal;
  std::string description;
  std::uint32_t index = 0;
  std::uint32_t offset = 0;  // first double in the State buffer
};

template <class T>
struct SignalTraits;
template <>
struct SignalTraits<double> {
  static constexpr SignalType kType = SignalType::Real;
  static constexpr int kWidth = 1;
};
template <>
struct SignalTraits<bool> {
  static constexpr SignalType kType = SignalType::Bool;
  static constexpr int kWidth = 1;
};
template <>
struct SignalTraits<Eigen::Vector3d> {
  static constexpr SignalType kType = SignalType::Vec3;
  static constexpr int kWidth = 3;
};
template <>
struct SignalTraits<Eigen::Isometry3d> {
  static constexpr SignalType kType = SignalType::Pose;
  static constexpr int kWidth = 7;  // x y z, then quaternion w x y z
};

// Untyped handle: enough to print a signal and to list what a guard reads or a flow writes.
struct SignalRef {
  const SignalInfo* info = nullptr;
  [[nodiscard]] bool valid() const { return info != nullptr; }
  [[nodiscard]] const std::string& name() const { return info->name; }
  friend bool operator==(SignalRef a, SignalRef b) { return a.info == b.info; }
};

template <class T>
struct Signal : SignalRef {
  using value_type = T;
};

class SignalSpace {
 public:
  // Declares a signal, or returns the existing one if the name and type match (skills of one
  // task share signals such as arm1/wrist/force). Throws if the name exists with another type.
  template <class T>
  Signal<T> declare(const std::string& name, const std::string& unit, SignalOrigin origin,
                    const std::string& description = {}) {
    Signal<T> s;
    s.info = &declare_untyped(name, SignalTraits<T>::kType, SignalTraits<T>::kWidth, unit, origin,
                              description);
    return s;
  }
  // The signal called `name`; throws naming it when it is absent or of another type.
  template <class T>
  [[nodiscard]] Signal<T> find(std::string_view name) const {
    Signal<T> s;
    s.info = &find_untyped(name, SignalTraits<T>::kType);
    return s;
  }
  [[nodiscard]] std::optional<SignalRef> lookup(std::string_view name) const;
  [[nodiscard]] const std::deque<SignalInfo>& signals() const { return signals_; }
  [[nodiscard]] std::uint32_t width() const { return width_; }

 private:
  const SignalInfo& declare_untyped(const std::string& name, SignalType type, int width,
                                    const std::string& unit, SignalOrigin origin,
                                    const std::string& description);
  [[nodiscard]] const SignalInfo& find_untyped(std::string_view name, SignalType type) const;

  std::deque<SignalInfo> signals_;  // deque: handles keep pointers to the entries
  std::map<std::string, std::uint32_t, std::less<>> by_name_;
  std::uint32_t width_ = 0;
};

// The values of X (plus the sim time), sized for one SignalSpace.
class State {
 public:
  explicit State(std::shared_ptr<const SignalSpace> space);

  [[nodiscard]] double get(Signal<double> s) const { return values_[s.info->offset]; }
  [[nodiscard]] bool get(Signal<bool> s) const { return values_[s.info->offset] != 0.0; }
  [[nodiscard]] Eigen::Vector3d get(Signal<Eigen::Vector3d> s) const {
    return Eigen::Vector3d::Map(&values_[s.info->offset]);
  }
  [[nodiscard]] Eigen::Isometry3d get(Signal<Eigen::Isometry3d> s) const;

  void set(Signal<double> s, double v) { values_[s.info->offset] = v; }
  void set(Signal<bool> s, bool v) { values_[s.info->offset] = v ? 1.0 : 0.0; }
  void set(Signal<Eigen::Vector3d> s, const Eigen::Vector3d& v) {
    Eigen::Vector3d::Map(&values_[s.info->offset]) = v;
  }
  void set(Signal<Eigen::Isometry3d> s, const Eigen::Isometry3d& T);

  // "6.12 N", "true", "(0.1, 0.2, 0.3) m": the value as a guard report prints it.
  [[nodiscard]] std::string format(SignalRef s) const;
  [[nodiscard]] const SignalSpace& space() const { return *space_; }

  double time_s = 0.0;

 private:
  std::shared_ptr<const SignalSpace> space_;
  std::vector<double> values_;
};

}  // namespace bimanip::skill
