#pragma once
// Typed skill parameters (BehaviorTree.CPP's ports, declared statically): each skill declares a
// schema; values given when the skill is built are checked against it, and every error names the
// skill and the parameter ("turn: parameter 'torque_limit_nm' = -1 is below its minimum 0").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace bimanip::skill {

enum class ParamType { Real, Integer, Boolean, Choice, Vector3, Pose, Path };
std::string_view to_string(ParamType type);

// Configurations visited in order (a joint path: one vector per via-point, all of one size).
using ConfigPath = std::vector<Eigen::VectorXd>;

using ParamValue =
    std::variant<double, long, bool, std::string, Eigen::Vector3d, Eigen::Isometry3d, ConfigPath>;

struct ParameterSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::string unit;
  std::string description;
  std::optional<ParamValue> default_value;  // absent: required
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // for Choice
  long size = 0;                     // for Path: each point's dimension
};

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Values by name. Reading a value of the wrong type or an absent one throws naming it.
class ParameterSet {
 public:
  ParameterSet& set(const std::string& name, ParamValue value) {
    values_[name] = std::move(value);
    return *this;
  }
  [[nodiscard]] bool contains(const std::string& name) const { return values_.count(name) > 0; }
  [[nodiscard]] double real(const std::string& name) const;
  [[nodiscard]] long integer(const std::string& name) const;
  [[nodiscard]] bool boolean(const std::string& name) const;
  [[nodiscard]] const std::string& choice(const std::string& name) const;
  [[nodiscard]] Eigen::Vector3d vector3(const std::string& name) const;
  [[nodiscard]] Eigen::Isometry3d pose(const std::string& name) const;
  [[nodiscard]] const ConfigPath& path(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  template <class T>
  [[nodiscard]] const T& get(const std::string& name, const char* type) const;
  std::map<std::string, ParamValue> values_;
};

class ParameterSchema {
 public:
  explicit ParameterSchema(std::string owner) : owner_(std::move(owner)) {}

  ParameterSchema& real(std::string name, std::string unit, std::optional<double> default_value,
                        double min, double max, std::string description);
  ParameterSchema& integer(std::string name, std::optional<long> default_value, long min, long max,
                           std::string description);
  ParameterSchema& boolean(std::string name, std::optional<bool> default_value,
                           std::string description);
  ParameterSchema& choice(std::string name, std::vector<std::string> choices,
                          std::optional<std::string> default_value, std::string description);
  ParameterSchema& vector3(std::string name, std::string unit,
                           std::optional<Eigen::Vector3d> default_value, std::string description);
  ParameterSchema& pose(std::string name, std::optional<Eigen::Isometry3d> default_value,
                        std::string description);
  // A path of `size`-vectors (unit: of each element); it may be empty unless required.
  ParameterSchema& path(std::string name, std::string unit, long size,
                        std::optional<ConfigPath> default_value, std::string description);

  // The given values checked (unknown, missing, wrong type, out of range, not a choice, not
  // finite) and completed with defaults. Throws ParameterError naming the parameter.
  [[nodiscard]] ParameterSet validate(const ParameterSet& given) const;

  [[nodiscard]] const std::vector<ParameterSpec>& specs() const { return specs_; }
  [[nodiscard]] const std::string& owner() const { return owner_; }

 private:
  ParameterSchema& add(ParameterSpec spec);
  void check_path(const ParameterSpec& spec, const ConfigPath& path) const;
  std::string owner_;
  std::vector<ParameterSpec> specs_;
};

std::string format_value(const ParamValue& value);

}  // namespace bimanip::skill
