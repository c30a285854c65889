#include "sim/mujoco_errors.hpp"

#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>

namespace bimanip::sim {
namespace {

// Thrown through MuJoCo's C frames; x86-64 C code carries unwind tables, and MuJoCo's own
// Python bindings rely on the same.
void on_error(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}
void on_warning(const char* message) { spdlog::warn("MuJoCo warning: {}", message); }

}  // namespace

void install_mujoco_handlers() {
  mju_user_error = on_error;
  mju_user_warning = on_warning;
}

}  // namespace bimanip::sim
