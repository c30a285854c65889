#include "bimanip/common/config_file.hpp"

#include <cstdlib>
#include <filesystem>

namespace bimanip::common {

std::string default_config_file(const char* env_var, const std::string& name) {
  if (const char* env = std::getenv(env_var)) return env;
  const std::filesystem::path source = std::filesystem::path(BIMANIP_SOURCE_CONFIG_DIR) / name;
  if (std::filesystem::exists(source)) return source.string();
  return (std::filesystem::path(BIMANIP_INSTALLED_CONFIG_DIR) / name).string();
}

}  // namespace bimanip::common
