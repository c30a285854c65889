#pragma once
// Where each corner and edge cubie shows its stickers in the 54-facelet string (URFDLB, each face
// row-major as in the usual net), in Kociemba's conventions. Private to vision/ until the cube
// layer's parse_facelets/to_facelets land; then these fold into those.

#include <array>
#include <string>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::vision::detail {

inline constexpr int kFacelets = 54;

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
  std::array<int, kFacelets> f{};
  for (int i = 0; i < kFacelets; ++i) f[i] = i / 9;
  for (int i = 0; i < cube::kCorners; ++i)
    for (int n = 0; n < 3; ++n) f[kCornerFacelet[i][(n + c.co[i]) % 3]] = kCornerColour[c.cp[i]][n];
  for (int i = 0; i < cube::kEdges; ++i)
    for (int n = 0; n < 2; ++n) f[kEdgeFacelet[i][(n + c.eo[i]) % 2]] = kEdgeColour[c.ep[i]][n];
  return f;
}

inline std::string facelet_string(const std::array<int, kFacelets>& faces) {
  std::string s(kFacelets, '?');
  for (int i = 0; i < kFacelets; ++i) s[i] = "URFDLB"[faces[i]];
  return s;
}

}  // namespace bimanip::vision::detail
