#pragma once
// Where the default configuration files (config/cell.yaml, config/task.yaml) are found, for a
// build tree and for an installed package alike.

#include <string>

namespace bimanip::common {

// The default path of config file `name` (e.g. "cell.yaml"): the environment variable `env_var`
// when it is set; else the source tree's config/ when the file is there (a build tree); else the
// installed package's copy (<prefix>/share/bimanip/config/).
[[nodiscard]] std::string default_config_file(const char* env_var, const std::string& name);

}  // namespace bimanip::common
