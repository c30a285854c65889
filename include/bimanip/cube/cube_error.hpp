#pragma once
// The one exception type of facelet parsing and validation. Each fault has its own kind so that
// callers (the vision layer, the `solve --batch` command) can react to it without parsing text,
// and its message says where the fault is: position and facelet name, cubie slot, colours, counts.

#include <stdexcept>
#include <string>
#include <string_view>

namespace bimanip::cube {

// In the order parse_facelets() checks them; the first fault found is the one reported.
enum class CubeFault {
  WrongLength,         // not 54 characters
  BadCharacter,        // not an upper-case letter (lower case, digit, space, other byte)
  CentresNotDistinct,  // two centres carry the same letter
  UnknownColour,       // a letter that is no centre's
  ColourCount,         // a colour not used exactly nine times
  ImpossibleCorner,    // three stickers that no corner cubie carries together
  ImpossibleEdge,      // two stickers that no edge cubie carries together
  DuplicateCorner,     // one corner cubie in two slots
  DuplicateEdge,       // one edge cubie in two slots
  TwistedCorner,       // corner orientations do not sum to 0 mod 3
  FlippedEdge,         // edge orientations do not sum to 0 mod 2
  Parity,              // corner and edge permutations of different parity
};

// The enumerator's name ("ImpossibleCorner"), for logs and tests.
std::string_view fault_name(CubeFault fault);

class CubeError : public std::invalid_argument {
 public:
  CubeError(CubeFault fault, const std::string& message)
      : std::invalid_argument(message), fault_(fault) {}
  [[nodiscard]] CubeFault fault() const noexcept { return fault_; }

 private:
  CubeFault fault_;
};

}  // namespace bimanip::cube
