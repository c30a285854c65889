#pragma once
// A table of small exact distances, 4 bits an entry (15: not yet known), 16 entries per 64-bit
// word. Twice the memory of a Mod3Table, but an entry is read on its own: no neighbour's
// distance is needed, so a search can probe states it did not reach by a move (the inverse of
// the current state, for the optimal solver).

#include <cstddef>
#include <cstdint>

#include "cube/mod3_table.hpp"

namespace bimanip::cube {

inline constexpr int kUnknownNibble = 15;

struct NibbleTable {
  Mod3Table::Words words;

  static NibbleTable unknown(std::size_t size) {
    return NibbleTable{Mod3Table::Words((size + 15) / 16, ~std::uint64_t{0})};
  }
  [[nodiscard]] int get(std::size_t i) const {
    return static_cast<int>(words[i >> 4] >> ((i & 15U) * 4) & 15U);
  }
  void set(std::size_t i, int value) {
    const unsigned shift = (i & 15U) * 4;
    std::uint64_t& w = words[i >> 4];
    w = (w & ~(std::uint64_t{15} << shift)) | (static_cast<std::uint64_t>(value) << shift);
  }
  // Non-temporal: the random reads of a table of gigabytes would otherwise flush the small
  // tables a search also reads from the last-level cache.
  void prefetch(std::size_t i) const { __builtin_prefetch(&words[i >> 4], 0, 0); }
};

}  // namespace bimanip::cube
