#pragma once
// A camera image as a binary PPM (P6) file: the format every image viewer opens, written with
// no image library. `sim-render` and `run` write their views with it.

#include <filesystem>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::app {

// Throws std::runtime_error if the file cannot be opened for writing.
void write_ppm(const std::filesystem::path& path, const effector::Image& img);

}  // namespace bimanip::app
