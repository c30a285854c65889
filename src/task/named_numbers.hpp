#pragma once
// A YAML map of named numbers read into doubles (the planner's `times` and `execution_times`),
// with errors that name the key: `section_name` + "." + key ("planner.times.approach_s: ...").

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

namespace bimanip::task {

// A null or missing section leaves every value as it is. Throws std::invalid_argument for a
// section that is not a map (`not_a_map` as the message), an unknown key, a value that is not a
// number, or one `valid` refuses (message: key, `rule`, the value as written).
inline void read_named_numbers(const YAML::Node& section, const std::string& section_name,
                               const std::string& not_a_map,
                               const std::map<std::string, double*>& keys,
                               const std::function<bool(const std::string&, double)>& valid,
                               const std::string& rule) {
  if (!section || section.IsNull()) return;
  if (!section.IsMap()) throw std::invalid_argument(not_a_map);
  for (const auto& entry : section) {
    const auto key = entry.first.as<std::string>();
    const auto it = keys.find(key);
    if (it == keys.end()) throw std::invalid_argument(section_name + "." + key + ": unknown key");
    double value = 0.0;
    try {
      value = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(section_name + "." + key + ": expected a number");
    }
    if (!std::isfinite(value) || !valid(key, value))
      throw std::invalid_argument(section_name + "." + key + ": " + rule + ", got " +
                                  entry.second.as<std::string>());
    *it->second = value;
  }
}

}  // namespace bimanip::task
