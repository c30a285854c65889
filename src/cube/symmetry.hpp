#pragma once
// The 16 symmetries of D4h (the cube symmetries that keep the U-D axis: 8 rotations and their
// mirror images) and the 120-degree rotation around the URF-DBL diagonal that maps the U-D axis
// to R-L and F-B. The two-phase tables are reduced by the first; the solvers search from three
// axes with the second.

#include <array>
#include <cstdint>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {

inline constexpr int kSyms = 16;
inline constexpr int kAxes = 3;

// Symmetry s = 8 * f2 + 2 * u4 + lr2 is S_F2^f2 * S_U4^u4 * S_LR2^lr2. Mirrored symmetries
// (odd s) carry corner orientations 3..5, Kociemba's encoding of a reflected corner.
const CubieCube& sym_cube(int s);
int sym_inverse(int s);

// The product a * b for cubes that may be reflections (corner orientation 0..5).
CubieCube sym_multiply(const CubieCube& a, const CubieCube& b);

// S_s * c * S_s^-1: the same cube seen through symmetry s.
CubieCube conjugate(const CubieCube& c, int s);
// The move that `m` becomes under conjugation by s: conjugate(move_cube(m), s) ==
// move_cube(result).
int conjugate_move(int s, int m);

// R^k * c * R^-k for the diagonal rotation R (k = 0, 1, 2): the U-D axis becomes the k-th axis.
CubieCube rotate_axis(const CubieCube& c, int k);
// The move that `m` becomes in the rotated frame: rotate_axis(move_cube(m), k).
int rotate_axis_move(int k, int m);
// R^k and R^-k themselves (rotations: corner orientations 0..2).
const CubieCube& axis_rotation(int k);
const CubieCube& axis_rotation_inverse(int k);

}  // namespace bimanip::cube
