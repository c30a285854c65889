#include "bimanip/skill/signal.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace bimanip::skill {

std::string_view to_string(SignalType type) {
  switch (type) {
    case SignalType::Real:
      return "real";
    case SignalType::Bool:
      return "bool";
    case SignalType::Vec3:
      return "vec3";
    case SignalType::Pose:
      return "pose";
  }
  return "?";
}

std::string_view to_string(SignalOrigin origin) {
  switch (origin) {
    case SignalOrigin::Sensor:
      return "sensor";
    case SignalOrigin::Parameter:
      return "parameter";
    case SignalOrigin::Engine:
      return "engine";
    case SignalOrigin::Internal:
      return "internal";
  }
  return "?";
}

const SignalInfo& SignalSpace::declare_untyped(const std::string& name, SignalType type, int width,
                                               const std::string& unit, SignalOrigin origin,
                                               const std::string& description) {
  if (name.empty()) throw std::invalid_argument("signal name must not be empty");
  if (auto it = by_name_.find(name); it != by_name_.end()) {
    const SignalInfo& existing = signals_[it->second];
    if (existing.type != type) {
      throw std::invalid_argument(fmt::format("signal '{}' is already declared as {}, not {}", name,
                                              to_string(existing.type), to_string(type)));
    }
    return existing;
  }
  SignalInfo info{
      name, type, unit, origin, description, static_cast<std::uint32_t>(signals_.size()), width_};
  width_ += static_cast<std::uint32_t>(width);
  by_name_.emplace(name, info.index);
  signals_.push_back(std::move(info));
  return signals_.back();
}

const SignalInfo& SignalSpace::find_untyped(std::string_view name, SignalType type) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) throw std::invalid_argument(fmt::format("no signal named '{}'", name));
  const SignalInfo& info = signals_[it->second];
  if (info.type != type) {
    throw std::invalid_argument(
        fmt::format("signal '{}' is {}, not {}", name, to_string(info.type), to_string(type)));
  }
  return info;
}

std::optional<SignalRef> SignalSpace::lookup(std::string_view name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return SignalRef{&signals_[it->second]};
}

State::State(std::shared_ptr<const SignalSpace> space)
    : space_(std::move(space)), values_(space_->width(), 0.0) {
  // Poses start at the identity (unit quaternion), not at an invalid all-zero quaternion.
  for (const SignalInfo& info : space_->signals()) {
    if (info.type == SignalType::Pose) values_[info.offset + 3] = 1.0;
  }
}

Eigen::Isometry3d State::get(Signal<Eigen::Isometry3d> s) const {
  const double* v = &values_[s.info->offset];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

void State::set(Signal<Eigen::Isometry3d> s, const Eigen::Isometry3d& T) {
  double* v = &values_[s.info->offset];
  const Eigen::Quaterniond q(T.rotation());
  v[0] = T.translation().x();
  v[1] = T.translation().y();
  v[2] = T.translation().z();
  v[3] = q.w();
  v[4] = q.x();
  v[5] = q.y();
  v[6] = q.z();
}

std::string State::format(SignalRef s) const {
  const double* v = &values_[s.info->offset];
  const std::string unit = s.info->unit.empty() ? "" : " " + s.info->unit;
  switch (s.info->type) {
    case SignalType::Real:
      return fmt::format("{:.6g}{}", v[0], unit);
    case SignalType::Bool:
      return v[0] != 0.0 ? "true" : "false";
    case SignalType::Vec3:
      return fmt::format("({:.4g}, {:.4g}, {:.4g}){}", v[0], v[1], v[2], unit);
    case SignalType::Pose:
      return fmt::format("p=({:.4g}, {:.4g}, {:.4g}) m q=({:.4g}, {:.4g}, {:.4g}, {:.4g})", v[0],
                         v[1], v[2], v[3], v[4], v[5], v[6]);
  }
  return "?";
}

}  // namespace bimanip::skill
