// Fuzzes the move parser: any bytes must give moves or std::invalid_argument, never a crash or
// hang; accepted moves must print and re-parse to themselves, and undo themselves on a cube.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "bimanip/cube/move.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bimanip::cube;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto moves = parse_moves(text);
    if (moves.size() > kMaxParsedMoves) std::abort();
    if (parse_moves(format_moves(moves)) != moves) std::abort();
    FaceletCube cube;
    apply_moves(cube, moves);
    apply_moves(cube, inverse(moves));
    if (cube != FaceletCube()) std::abort();
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
  return 0;
}
