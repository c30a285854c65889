#pragma once
// A cube's stickers as face indices (URFDLB: 0..5) and back to a facelet string, for the colour
// resolver and the vision tests. Where the cubies show their stickers is the cube layer's
// (bimanip/cube/facelet_tables.hpp).

#include <array>
#include <string>
#include <string_view>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/facelet_tables.hpp"

namespace bimanip::vision::detail {

using cube::kFacelets;

// Face index (URFDLB) shown at each facelet of a cube.
inline std::array<int, kFacelets> facelet_faces(const cube::CubieCube& c) {
  const std::string letters = cube::to_facelets(c);
  std::array<int, kFacelets> f{};
  for (int i = 0; i < kFacelets; ++i)
    f[i] = static_cast<int>(std::string_view("URFDLB").find(letters[i]));
  return f;
}

inline std::string facelet_string(const std::array<int, kFacelets>& faces) {
  std::string s(kFacelets, '?');
  for (int i = 0; i < kFacelets; ++i) s[i] = "URFDLB"[faces[i]];
  return s;
}

}  // namespace bimanip::vision::detail
