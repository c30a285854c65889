#pragma once
// Loads the cell (both arms, bases, cube) from config/cell.yaml. Every missing or malformed key
// is a CellConfigError naming its path, e.g. "arms[1].joints[2].limits.upper: expected a number".
// Lengths are metres; angles are radians unless the file says `units: {angle: deg}`.

#include <stdexcept>
#include <string>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::robot {

class CellConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates the file at `path` (the message starts with the path).
[[nodiscard]] CellModel load_cell_model(const std::string& path);
// Same, from YAML text; `source` names it in error messages.
[[nodiscard]] CellModel parse_cell_model(const std::string& yaml_text,
                                         const std::string& source = "<yaml>");

// The default cell file: $BIMANIP_CELL, else the source tree's config/cell.yaml, else the installed
// copy under <CMAKE_INSTALL_PREFIX>/share/bimanip/config/ (common::default_config_file).
[[nodiscard]] std::string default_cell_path();

}  // namespace bimanip::robot
