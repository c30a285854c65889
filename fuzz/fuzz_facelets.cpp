// Fuzzes the facelet parser and validator: any bytes must give a cube or a CubeError, never a
// crash; an accepted string must round-trip through the cubie state.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "bimanip/cube/facelet_cube.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bimanip::cube;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const CubieCube c = parse_facelets(text);
    if (c.corner_parity() != c.edge_parity()) std::abort();
    if (parse_facelets(to_facelets(c)) != c) std::abort();
    if (FaceletCube::parse(text).str() != text) std::abort();
  } catch (const CubeError& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
  return 0;
}
