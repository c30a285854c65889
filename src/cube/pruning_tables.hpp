#pragma once
// Pruning tables: exact distances (in face turns of the given move set) over a pair of
// coordinates, found by breadth-first search from the solved state. Admissible heuristics for
// the IDA* searches. Symmetry-reduced tables index the first coordinate by its D4h class.

#include <cstdint>
#include <vector>

#include "cube/move_tables.hpp"
#include "cube/sym_classes.hpp"

namespace bimanip::cube {

using PruneTable =
    std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>>;  // distance per index

// One coordinate as the search sees it: its move table, the table's width, and for each move
// of the set being searched, the column of that move in the table.
struct CoordMoves {
  const MoveTable* table = nullptr;
  int width = 0;
  std::vector<int> columns;
  [[nodiscard]] int next(int raw, int i) const { return (*table)[raw * width + columns[i]]; }
};

// Distances over class(first) * size2 + conj(second, sym(first)); `conj2` is the second
// coordinate's conjugation table.
PruneTable build_sym_prune_table(const SymClasses& classes, const CoordMoves& first, int size2,
                                 const CoordMoves& second, const MoveTable& conj2);

}  // namespace bimanip::cube
