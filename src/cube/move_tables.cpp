#include "cube/move_tables.hpp"

#include "cube/coordinates.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {
namespace {

using Getter = int (*)(const CubieCube&);
using Setter = void (*)(CubieCube&, int);

MoveTable full_turn_table(int size, Getter get, Setter set) {
  MoveTable table(static_cast<std::size_t>(size) * kMoves);
  for (int v = 0; v < size; ++v) {
    CubieCube c;
    set(c, v);
    for (int m = 0; m < kMoves; ++m)
      table[v * kMoves + m] = static_cast<std::uint16_t>(get(c * move_cube(m)));
  }
  return table;
}

MoveTable phase2_table(int size, Getter get, Setter set) {
  MoveTable table(static_cast<std::size_t>(size) * kPhase2Moves);
  for (int v = 0; v < size; ++v) {
    CubieCube c;
    set(c, v);
    for (int i = 0; i < kPhase2Moves; ++i) {
      table[v * kPhase2Moves + i] =
          static_cast<std::uint16_t>(get(c * move_cube(kPhase2MoveList[i])));
    }
  }
  return table;
}

MoveTable conj_table(int size, Getter get, Setter set) {
  MoveTable table(static_cast<std::size_t>(size) * kSyms);
  for (int v = 0; v < size; ++v) {
    CubieCube c;
    set(c, v);
    for (int s = 0; s < kSyms; ++s)
      table[v * kSyms + s] = static_cast<std::uint16_t>(get(conjugate(c, s)));
  }
  return table;
}

}  // namespace

MoveTable build_twist_move_table() { return full_turn_table(kTwists, twist, set_twist); }
MoveTable build_flip_move_table() { return full_turn_table(kFlips, flip, set_flip); }
MoveTable build_slice_move_table() { return full_turn_table(kSlices, slice, set_slice); }
MoveTable build_corner_perm_move_table() {
  return full_turn_table(kCornerPerms, corner_perm, set_corner_perm);
}
MoveTable build_ud_edge_perm_move_table() {
  return phase2_table(kUdEdgePerms, ud_edge_perm, set_ud_edge_perm);
}
MoveTable build_slice_perm_move_table() {
  return phase2_table(kSlicePerms, slice_perm, set_slice_perm);
}

MoveTable build_corner_comb_move_table() {
  return phase2_table(kCombs, corner_comb, set_corner_comb);
}
MoveTable build_corner_comb_full_move_table() {
  return full_turn_table(kCombs, corner_comb, set_corner_comb);
}
MoveTable build_ud_edge_comb_move_table() {
  return phase2_table(kCombs, ud_edge_comb, set_ud_edge_comb);
}

MoveTable build_twist_conj_table() { return conj_table(kTwists, twist, set_twist); }
MoveTable build_slice_conj_table() { return conj_table(kSlices, slice, set_slice); }
MoveTable build_corner_perm_conj_table() {
  return conj_table(kCornerPerms, corner_perm, set_corner_perm);
}
MoveTable build_ud_edge_perm_conj_table() {
  return conj_table(kUdEdgePerms, ud_edge_perm, set_ud_edge_perm);
}
MoveTable build_slice_perm_conj_table() {
  return conj_table(kSlicePerms, slice_perm, set_slice_perm);
}
MoveTable build_corner_comb_conj_table() {
  return conj_table(kCombs, corner_comb, set_corner_comb);
}
MoveTable build_ud_edge_comb_conj_table() {
  return conj_table(kCombs, ud_edge_comb, set_ud_edge_comb);
}

MoveTable combine_tables(const MoveTable& a, const MoveTable& b, int size_b, int width) {
  const std::size_t size_a = a.size() / static_cast<std::size_t>(width);
  MoveTable table(size_a * static_cast<std::size_t>(size_b) * static_cast<std::size_t>(width));
  for (std::size_t x = 0; x < size_a; ++x) {
    for (int y = 0; y < size_b; ++y) {
      for (int k = 0; k < width; ++k) {
        table[(x * size_b + y) * width + k] =
            static_cast<std::uint16_t>(a[x * width + k] * size_b + b[y * width + k]);
      }
    }
  }
  return table;
}

}  // namespace bimanip::cube
