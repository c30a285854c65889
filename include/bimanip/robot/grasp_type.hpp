#pragma once
// How many layers a grasp immobilises (Sec. 4.1 of the paper): f1 the one layer under the
// approached face, f2 the two layers next to it.

#include <cstdint>
#include <string_view>

namespace bimanip::robot {

enum class GraspType : std::uint8_t { F1, F2 };  // one slice, two slices

constexpr int layers_held(GraspType type) { return type == GraspType::F1 ? 1 : 2; }
std::string_view to_string(GraspType type);  // "f1", "f2"
// Throws std::invalid_argument naming the text if it is neither "f1" nor "f2".
GraspType parse_grasp_type(std::string_view text);

}  // namespace bimanip::robot
