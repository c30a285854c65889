#pragma once
// Coordinate move tables (coordinate x move -> coordinate) and symmetry conjugation tables
// (coordinate x symmetry -> coordinate), built from the cubie level once. The searches never
// touch cubies in their inner loops; they look these up.

#include <cstdint>
#include <vector>

#include "cube/huge_page_allocator.hpp"

namespace bimanip::cube {

using MoveTable =
    std::vector<std::uint16_t, HugePageAllocator<std::uint16_t>>;  // [raw * width + move]

// Full-turn tables are 18 wide (move index); phase-2 tables are 10 wide (phase-2 move index,
// position in kPhase2MoveList).
MoveTable build_twist_move_table();
MoveTable build_flip_move_table();
MoveTable build_slice_move_table();
MoveTable build_corner_perm_move_table();
MoveTable build_ud_edge_perm_move_table();
MoveTable build_slice_perm_move_table();
MoveTable build_corner_comb_move_table();
MoveTable build_ud_edge_comb_move_table();
// The corner combination under all 18 moves (the optimal solver's table; any cube has one).
MoveTable build_corner_comb_full_move_table();

// [raw * 16 + s]: the coordinate of S_s * c * S_s^-1 (well defined under D4h for these).
MoveTable build_twist_conj_table();
MoveTable build_slice_conj_table();
MoveTable build_corner_perm_conj_table();
MoveTable build_ud_edge_perm_conj_table();
MoveTable build_slice_perm_conj_table();
MoveTable build_corner_comb_conj_table();
MoveTable build_ud_edge_comb_conj_table();

// The pair (a, b) as one coordinate a * size_b + b, from two tables of the same width.
MoveTable combine_tables(const MoveTable& a, const MoveTable& b, int size_b, int width);

}  // namespace bimanip::cube
