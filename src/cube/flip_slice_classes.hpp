#pragma once
// The flip-slice coordinate (edge orientations and the places of the four UD-slice edges, the
// edge part of phase 1) reduced by the 16 symmetries of D4h: 1,013,760 raw values in 64,430
// classes. The flip alone is not well defined under conjugation (a quarter turn about U-D flips
// the slice edges), the pair is.

#include "cube/coordinates.hpp"
#include "cube/move_tables.hpp"
#include "cube/sym_classes.hpp"

namespace bimanip::cube {

inline constexpr int kFlipSlices = kFlips * kSlices;
inline constexpr int kFlipSliceClasses = 64430;

constexpr int flip_slice(int flip, int slice) { return slice * kFlips + flip; }

// `slice_conj` is the slice coordinate's conjugation table [slice * 16 + s].
SymClasses build_flip_slice_classes(const MoveTable& slice_conj);

}  // namespace bimanip::cube
