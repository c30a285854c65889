#pragma once
// Cubie cube to facelet string with Kociemba's corner/edge facelet tables, written here so the
// sim tests check the geometric sticker model against an independent derivation.

#include <string>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::sim::test {

inline std::string kociemba_facelets(const cube::CubieCube& c) {
  // Facelet numbers 0..53 = U1..U9 R1..R9 F1..F9 D1..D9 L1..L9 B1..B9.
  constexpr int U = 0, R = 9, F = 18, D = 27, L = 36, B = 45;
  static const int corner_facelet[8][3] = {
      {U + 8, R + 0, F + 2}, {U + 6, F + 0, L + 2}, {U + 0, L + 0, B + 2}, {U + 2, B + 0, R + 2},
      {D + 2, F + 8, R + 6}, {D + 0, L + 8, F + 6}, {D + 6, B + 8, L + 6}, {D + 8, R + 8, B + 6}};
  static const int edge_facelet[12][2] = {{U + 5, R + 1}, {U + 7, F + 1}, {U + 3, L + 1},
                                          {U + 1, B + 1}, {D + 5, R + 7}, {D + 1, F + 7},
                                          {D + 3, L + 7}, {D + 7, B + 7}, {F + 5, R + 3},
                                          {F + 3, L + 5}, {B + 5, L + 3}, {B + 3, R + 5}};
  std::string s(54, '?');
  for (int f = 0; f < 6; ++f) s[f * 9 + 4] = "URFDLB"[f];
  for (int i = 0; i < 8; ++i) {
    for (int n = 0; n < 3; ++n) {
      // The colour of cubie cp[i]'s n-th facelet, as the face letter of its solved place.
      const int home = corner_facelet[c.cp[i]][n];
      s[corner_facelet[i][(n + c.co[i]) % 3]] = "URFDLB"[home / 9];
    }
  }
  for (int i = 0; i < 12; ++i) {
    for (int n = 0; n < 2; ++n) {
      const int home = edge_facelet[c.ep[i]][n];
      s[edge_facelet[i][(n + c.eo[i]) % 2]] = "URFDLB"[home / 9];
    }
  }
  return s;
}

}  // namespace bimanip::sim::test
