#include "bimanip/cube/cube_error.hpp"

#include <array>

namespace bimanip::cube {

std::string_view fault_name(CubeFault fault) {
  static constexpr std::array<std::string_view, 12> kNames{
      "WrongLength",   "BadCharacter",     "CentresNotDistinct", "UnknownColour",
      "ColourCount",   "ImpossibleCorner", "ImpossibleEdge",     "DuplicateCorner",
      "DuplicateEdge", "TwistedCorner",    "FlippedEdge",        "Parity"};
  const auto i = static_cast<std::size_t>(fault);
  return i < kNames.size() ? kNames[i] : std::string_view{"UnknownFault"};
}

}  // namespace bimanip::cube
