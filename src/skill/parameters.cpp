#include "bimanip/skill/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace bimanip::skill {

std::string_view to_string(ParamType type) {
  switch (type) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::Choice:
      return "choice";
    case ParamType::Vector3:
      return "vector3";
    case ParamType::Pose:
      return "pose";
    case ParamType::Path:
      return "path";
  }
  return "?";
}

namespace {
ParamType type_of(const ParamValue& v) {
  switch (v.index()) {
    case 0:
      return ParamType::Real;
    case 1:
      return ParamType::Integer;
    case 2:
      return ParamType::Boolean;
    case 3:
      return ParamType::Choice;
    case 4:
      return ParamType::Vector3;
    case 5:
      return ParamType::Pose;
    default:
      return ParamType::Path;
  }
}
}  // namespace

std::string format_value(const ParamValue& value) {
  switch (value.index()) {
    case 0:
      return fmt::format("{:g}", std::get<double>(value));
    case 1:
      return fmt::format("{}", std::get<long>(value));
    case 2:
      return std::get<bool>(value) ? "true" : "false";
    case 3:
      return std::get<std::string>(value);
    case 4: {
      const auto& v = std::get<Eigen::Vector3d>(value);
      return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z());
    }
    case 6:
      return fmt::format("{} points", std::get<ConfigPath>(value).size());
    default: {
      const auto& T = std::get<Eigen::Isometry3d>(value);
      const Eigen::Quaterniond q(T.rotation());
      return fmt::format("p=({:g}, {:g}, {:g}) q=({:g}, {:g}, {:g}, {:g})", T.translation().x(),
                         T.translation().y(), T.translation().z(), q.w(), q.x(), q.y(), q.z());
    }
  }
}

template <class T>
const T& ParameterSet::get(const std::string& name, const char* type) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw ParameterError(fmt::format("parameter '{}' is not set", name));
  if (const T* v = std::get_if<T>(&it->second)) return *v;
  throw ParameterError(fmt::format("parameter '{}' is not a {}", name, type));
}

double ParameterSet::real(const std::string& name) const { return get<double>(name, "real"); }
long ParameterSet::integer(const std::string& name) const { return get<long>(name, "integer"); }
bool ParameterSet::boolean(const std::string& name) const { return get<bool>(name, "boolean"); }
const std::string& ParameterSet::choice(const std::string& name) const {
  return get<std::string>(name, "choice");
}
Eigen::Vector3d ParameterSet::vector3(const std::string& name) const {
  return get<Eigen::Vector3d>(name, "vector3");
}
Eigen::Isometry3d ParameterSet::pose(const std::string& name) const {
  return get<Eigen::Isometry3d>(name, "pose");
}
const ConfigPath& ParameterSet::path(const std::string& name) const {
  return get<ConfigPath>(name, "path");
}

namespace {
ParameterSpec spec_of(std::string name, ParamType type, std::string unit, std::string description) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.unit = std::move(unit);
  s.description = std::move(description);
  return s;
}
}  // namespace

ParameterSchema& ParameterSchema::add(ParameterSpec spec) {
  if (std::any_of(specs_.begin(), specs_.end(),
                  [&](const auto& s) { return s.name == spec.name; })) {
    throw std::invalid_argument(
        fmt::format("{}: parameter '{}' declared twice", owner_, spec.name));
  }
  specs_.push_back(std::move(spec));
  return *this;
}

ParameterSchema& ParameterSchema::real(std::string name, std::string unit,
                                       std::optional<double> default_value, double min, double max,
                                       std::string description) {
  ParameterSpec s{
      std::move(name), ParamType::Real, std::move(unit), std::move(description), {}, min, max, {}};
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::integer(std::string name, std::optional<long> default_value,
                                          long min, long max, std::string description) {
  ParameterSpec s{
      std::move(name),          ParamType::Integer,       "", std::move(description), {},
      static_cast<double>(min), static_cast<double>(max), {}};
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::boolean(std::string name, std::optional<bool> default_value,
                                          std::string description) {
  ParameterSpec s = spec_of(std::move(name), ParamType::Boolean, "", std::move(description));
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::choice(std::string name, std::vector<std::string> choices,
                                         std::optional<std::string> default_value,
                                         std::string description) {
  ParameterSpec s = spec_of(std::move(name), ParamType::Choice, "", std::move(description));
  s.choices = std::move(choices);
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::vector3(std::string name, std::string unit,
                                          std::optional<Eigen::Vector3d> default_value,
                                          std::string description) {
  ParameterSpec s =
      spec_of(std::move(name), ParamType::Vector3, std::move(unit), std::move(description));
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::pose(std::string name,
                                       std::optional<Eigen::Isometry3d> default_value,
                                       std::string description) {
  ParameterSpec s = spec_of(std::move(name), ParamType::Pose, "m, rad", std::move(description));
  if (default_value) s.default_value = *default_value;
  return add(std::move(s));
}

ParameterSchema& ParameterSchema::path(std::string name, std::string unit, long size,
                                       std::optional<ConfigPath> default_value,
                                       std::string description) {
  ParameterSpec s =
      spec_of(std::move(name), ParamType::Path, std::move(unit), std::move(description));
  s.size = size;
  if (default_value) s.default_value = std::move(*default_value);
  return add(std::move(s));
}

void ParameterSchema::check_path(const ParameterSpec& spec, const ConfigPath& path) const {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != spec.size) {
      throw ParameterError(fmt::format("{}: parameter '{}' point {} has {} values, expected {}",
                                       owner_, spec.name, i, path[i].size(), spec.size));
    }
    if (!path[i].allFinite())
      throw ParameterError(
          fmt::format("{}: parameter '{}' point {} is not finite", owner_, spec.name, i));
  }
}

ParameterSet ParameterSchema::validate(const ParameterSet& given) const {
  for (const auto& entry : given.values()) {
    const std::string& name = entry.first;  // not a structured binding: clang 14 cannot capture one
    if (std::none_of(specs_.begin(), specs_.end(), [&](const auto& s) { return s.name == name; })) {
      std::vector<std::string> known;
      for (const auto& s : specs_) known.push_back(s.name);
      throw ParameterError(fmt::format("{}: unknown parameter '{}' (known: {})", owner_, name,
                                       fmt::join(known, ", ")));
    }
  }
  ParameterSet out;
  for (const ParameterSpec& spec : specs_) {
    ParamValue value;
    if (auto it = given.values().find(spec.name); it != given.values().end()) {
      value = it->second;
      // An integer given where a real is declared is a real (1 means 1.0 N).
      if (spec.type == ParamType::Real && value.index() == 1)
        value = static_cast<double>(std::get<long>(value));
    } else if (spec.default_value) {
      value = *spec.default_value;
    } else {
      throw ParameterError(
          fmt::format("{}: parameter '{}' is required ({})", owner_, spec.name, spec.description));
    }
    if (type_of(value) != spec.type) {
      throw ParameterError(fmt::format("{}: parameter '{}' must be a {}, got a {}", owner_,
                                       spec.name, to_string(spec.type), to_string(type_of(value))));
    }
    const auto check_range = [&](double v) {
      if (!std::isfinite(v))
        throw ParameterError(fmt::format("{}: parameter '{}' is not finite", owner_, spec.name));
      if (v < spec.min) {
        throw ParameterError(fmt::format("{}: parameter '{}' = {:g} is below its minimum {:g}{}",
                                         owner_, spec.name, v, spec.min,
                                         spec.unit.empty() ? "" : " " + spec.unit));
      }
      if (v > spec.max) {
        throw ParameterError(fmt::format("{}: parameter '{}' = {:g} is above its maximum {:g}{}",
                                         owner_, spec.name, v, spec.max,
                                         spec.unit.empty() ? "" : " " + spec.unit));
      }
    };
    if (spec.type == ParamType::Real) check_range(std::get<double>(value));
    if (spec.type == ParamType::Integer) check_range(static_cast<double>(std::get<long>(value)));
    if (spec.type == ParamType::Vector3 && !std::get<Eigen::Vector3d>(value).allFinite()) {
      throw ParameterError(fmt::format("{}: parameter '{}' is not finite", owner_, spec.name));
    }
    if (spec.type == ParamType::Pose && !std::get<Eigen::Isometry3d>(value).matrix().allFinite()) {
      throw ParameterError(fmt::format("{}: parameter '{}' is not finite", owner_, spec.name));
    }
    if (spec.type == ParamType::Path) check_path(spec, std::get<ConfigPath>(value));
    if (spec.type == ParamType::Choice) {
      const auto& v = std::get<std::string>(value);
      if (std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end()) {
        throw ParameterError(fmt::format("{}: parameter '{}' = '{}' is not one of: {}", owner_,
                                         spec.name, v, fmt::join(spec.choices, ", ")));
      }
    }
    out.set(spec.name, std::move(value));
  }
  return out;
}

}  // namespace bimanip::skill
