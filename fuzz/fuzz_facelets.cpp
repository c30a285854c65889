// Fuzzes the facelet parser and validator: any bytes must give a cube or a CubeError, never a
// crash; an accepted string must round-trip through the cubie state. Raw bytes rarely get past
// the character checks, so each input is also mapped onto 54 face letters to reach the cubie
// checks (impossible cubies, duplicates, twist, flip, parity).

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "bimanip/cube/facelet_cube.hpp"

namespace {

void check(std::string_view text) {
  using namespace bimanip::cube;
  try {
    const CubieCube c = parse_facelets(text);
    if (c.corner_parity() != c.edge_parity()) std::abort();
    if (parse_facelets(to_facelets(c)) != c) std::abort();
    if (FaceletCube::parse(text).str() != text) std::abort();
  } catch (const CubeError& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check(std::string_view(reinterpret_cast<const char*>(data), size));
  // The input as sticker changes on a solved cube: byte k < 216 paints facelet k face byte%6.
  std::array<char, 54> letters{};
  for (std::size_t i = 0; i < letters.size(); ++i) letters[i] = "URFDLB"[i / 9];
  for (std::size_t i = 0; i < size && i < letters.size(); ++i)
    if (data[i] < 6 * 36) letters[i] = "URFDLB"[data[i] % 6];
  check(std::string_view(letters.data(), letters.size()));
  return 0;
}
