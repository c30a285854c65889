#pragma once
// A table of small distances stored as distance mod 3 in 2 bits (value 3: not yet known), 32
// entries per 64-bit word. A search that knows the exact distance of a state gets each
// neighbour's exactly from its residue, since one move changes a distance by at most one.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cube/huge_page_allocator.hpp"

namespace bimanip::cube {

inline constexpr int kUnknownResidue = 3;

struct Mod3Table {
  using Words = std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>>;
  Words words;

  static Mod3Table unknown(std::size_t size) {
    return Mod3Table{Words((size + 31) / 32, ~std::uint64_t{0})};
  }
  [[nodiscard]] int get(std::size_t i) const {
    return static_cast<int>(words[i >> 5] >> ((i & 31U) * 2) & 3U);
  }
  void set(std::size_t i, int residue) {
    const unsigned shift = (i & 31U) * 2;
    std::uint64_t& w = words[i >> 5];
    w = (w & ~(std::uint64_t{3} << shift)) | (static_cast<std::uint64_t>(residue) << shift);
  }
  // Bit 2k of the result is set where entry k of word w equals `residue` (0..3).
  [[nodiscard]] std::uint64_t matches(std::size_t w, int residue) const {
    constexpr std::uint64_t kLow = 0x5555555555555555ULL;
    const std::uint64_t x = words[w] ^ (kLow * static_cast<std::uint64_t>(residue));
    return ~(x | x >> 1) & kLow;
  }
};

// The exact distance of a neighbour of a state at distance `dist`, from its residue.
constexpr int next_distance(int dist, int residue) {
  constexpr int kStep[3] = {0, 1, -1};
  return dist + kStep[(residue - dist % 3 + 3) % 3];
}

}  // namespace bimanip::cube
