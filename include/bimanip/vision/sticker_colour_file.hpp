#pragma once
// Measured sticker colours as JSON, the format of dwalton76/rubiks-color-resolver:
// {"1": [R, G, B], ..., "54": [R, G, B]}, squares numbered from 1, nine per face, row-major in the
// usual net, faces in the order U, L, F, R, B, D (not URFDLB).

#include <string>
#include <string_view>

#include "bimanip/vision/colour_resolver.hpp"

namespace bimanip::vision {

// Parses the JSON text; throws std::invalid_argument naming the square or value that is wrong.
CubeColours parse_sticker_colours(std::string_view json_text);
// Reads and parses a file; errors name the file.
CubeColours load_sticker_colours(const std::string& path);

}  // namespace bimanip::vision
