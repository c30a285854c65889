#include "cube/sym_classes.hpp"

#include "cube/symmetry.hpp"

namespace bimanip::cube {

SymClasses reduce_by_symmetry(const MoveTable& conj, int size) {
  return reduce_by_symmetry(size, [&conj](int raw, int s) { return int{conj[raw * kSyms + s]}; });
}

SymClasses reduce_by_symmetry(int size, const std::function<int(int, int)>& conj) {
  constexpr std::uint32_t kUnset = 0xFFFFFFFFU;
  SymClasses classes;
  classes.raw_to_class.assign(static_cast<std::size_t>(size), kUnset);
  for (int raw = 0; raw < size; ++raw) {
    if (classes.raw_to_class[raw] != kUnset) continue;
    const auto cls = static_cast<std::uint32_t>(classes.rep.size());
    std::uint16_t stab = 0;
    for (int s = 0; s < kSyms; ++s) {
      const int image = conj(raw, s);
      if (image == raw) stab = static_cast<std::uint16_t>(stab | (1U << s));
      // image = conj_s(raw), so conj_{s^-1}(image) = raw, the representative.
      if (classes.raw_to_class[image] == kUnset) {
        classes.raw_to_class[image] = cls << 4 | static_cast<std::uint32_t>(sym_inverse(s));
      }
    }
    classes.rep.push_back(static_cast<std::uint32_t>(raw));
    classes.stabilizer.push_back(stab);
  }
  return classes;
}

}  // namespace bimanip::cube
