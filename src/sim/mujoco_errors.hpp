#pragma once
// MuJoCo's default error handler prints and waits for Enter (then exits): a test or CI would
// hang. These handlers turn errors into C++ exceptions and warnings into log lines.

namespace bimanip::sim {

// Idempotent; called by everything in sim/ that creates a model.
void install_mujoco_handlers();

}  // namespace bimanip::sim
