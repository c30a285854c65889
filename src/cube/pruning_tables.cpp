#include "cube/pruning_tables.hpp"

#include "cube/symmetry.hpp"

namespace bimanip::cube {
namespace {

constexpr std::uint8_t kUnknown = 0xFF;

// Layer-by-layer BFS over `size` indices. `neighbors(index, emit)` calls emit(j) for every index
// one move away (emit returns true to stop early). Forward while the frontier is small, then
// backward (each unknown index looks for a neighbour in the last layer), which is much cheaper
// once most of the space is known.
template <class Neighbors>
PruneTable breadth_first(std::size_t size, Neighbors neighbors) {
  PruneTable table(size, kUnknown);
  table[0] = 0;
  std::size_t known = 1;
  for (std::uint8_t depth = 0; known < size && depth < kUnknown - 1; ++depth) {
    const bool backward = known > size / 3;
    std::size_t found = 0;
    for (std::size_t i = 0; i < size; ++i) {
      if (backward) {
        if (table[i] != kUnknown) continue;
        bool hit = false;
        neighbors(i, [&](std::size_t j) { return hit = table[j] == depth; });
        if (hit) {
          table[i] = static_cast<std::uint8_t>(depth + 1);
          ++found;
        }
      } else {
        if (table[i] != depth) continue;
        neighbors(i, [&](std::size_t j) {
          if (table[j] == kUnknown) {
            table[j] = static_cast<std::uint8_t>(depth + 1);
            ++found;
          }
          return false;
        });
      }
    }
    if (found == 0) break;
    known += found;
  }
  return table;
}

}  // namespace

PruneTable build_sym_prune_table(const SymClasses& classes, const CoordMoves& first, int size2,
                                 const CoordMoves& second, const MoveTable& conj2) {
  const int moves = static_cast<int>(first.columns.size());
  return breadth_first(
      static_cast<std::size_t>(classes.count()) * size2, [&](std::size_t index, auto&& emit) {
        const int a = classes.rep[index / size2];
        const int b = static_cast<int>(index % size2);
        for (int i = 0; i < moves; ++i) {
          const int a2 = first.next(a, i);
          const int cls = classes.class_of(a2);
          const int b2 = conj2[second.next(b, i) * kSyms + classes.sym_of(a2)];
          const std::size_t base = static_cast<std::size_t>(cls) * size2;
          if (emit(base + b2)) return;
          // A class fixed by some symmetries: the equivalent second coordinates are the same state.
          for (unsigned stab = classes.stabilizer[cls] >> 1, s = 1; stab != 0; stab >>= 1, ++s) {
            if ((stab & 1U) != 0 && emit(base + conj2[b2 * kSyms + s])) return;
          }
        }
      });
}

}  // namespace bimanip::cube
