#pragma once
// A raw coordinate reduced by the 16 symmetries of D4h: each raw value maps to its class and to a
// symmetry taking it to the class representative. Pruning tables indexed by class are ~16 times
// smaller than raw ones at the same strength.

#include <cstdint>
#include <functional>
#include <vector>

#include "cube/huge_page_allocator.hpp"
#include "cube/move_tables.hpp"

namespace bimanip::cube {

struct SymClasses {
  // class << 4 | s, with conj_s(raw) == rep[class]
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> raw_to_class;
  std::vector<std::uint32_t> rep;         // class -> its smallest raw value
  std::vector<std::uint16_t> stabilizer;  // class -> mask of s with conj_s(rep) == rep

  [[nodiscard]] int count() const { return static_cast<int>(rep.size()); }
  [[nodiscard]] int class_of(int raw) const { return static_cast<int>(raw_to_class[raw] >> 4); }
  [[nodiscard]] int sym_of(int raw) const { return static_cast<int>(raw_to_class[raw] & 15U); }
};

// `conj` is a conjugation table [raw * 16 + s] of a coordinate with `size` values.
SymClasses reduce_by_symmetry(const MoveTable& conj, int size);
// The same for a coordinate too large for a table of 16 conjugates per value: `conj(raw, s)`.
SymClasses reduce_by_symmetry(int size, const std::function<int(int, int)>& conj);

}  // namespace bimanip::cube
