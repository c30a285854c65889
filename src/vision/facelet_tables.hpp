#pragma once
// Where each corner and edge cubie shows its stickers in the 54-facelet string (URFDLB, each face
// row-major as in the usual net), in Kociemba's conventions: the colour resolver prices every
// (cubie, slot, orientation) from them. The cube layer keeps the same tables privately;
// test_facelet_tables checks these against its to_facelets().

#include <array>
#include <string>
#include <string_view>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/cube/facelet_cube.hpp"

namespace bimanip::vision::detail {

using cube::kFacelets;

// Facelet index of face f, position p (0..8): f * 9 + p, faces in URFDLB order.
inline constexpr std::array<std::array<int, 3>, cube::kCorners> kCornerFacelet{{
    {8, 9, 20},
    {6, 18, 38},
    {0, 36, 47},
    {2, 45, 11},
    {29, 26, 15},
    {27, 44, 24},
    {33, 53, 42},
    {35, 17, 51},
}};
inline constexpr std::array<std::array<int, 2>, cube::kEdges> kEdgeFacelet{{
    {5, 10},
    {7, 19},
    {3, 37},
    {1, 46},
    {32, 16},
    {28, 25},
    {30, 43},
    {34, 52},
    {23, 12},
    {21, 41},
    {50, 39},
    {48, 14},
}};
// The faces (colours) of each cubie, clockwise from its U/D sticker (edges: U/D or F/B first).
inline constexpr std::array<std::array<int, 3>, cube::kCorners> kCornerColour{{
    {0, 1, 2},
    {0, 2, 4},
    {0, 4, 5},
    {0, 5, 1},
    {3, 2, 1},
    {3, 4, 2},
    {3, 5, 4},
    {3, 1, 5},
}};
inline constexpr std::array<std::array<int, 2>, cube::kEdges> kEdgeColour{{
    {0, 1},
    {0, 2},
    {0, 4},
    {0, 5},
    {3, 1},
    {3, 2},
    {3, 4},
    {3, 5},
    {2, 1},
    {2, 4},
    {5, 4},
    {5, 1},
}};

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
