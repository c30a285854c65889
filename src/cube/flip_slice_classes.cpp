#include "cube/flip_slice_classes.hpp"

#include "cube/symmetry.hpp"

namespace bimanip::cube {

SymClasses build_flip_slice_classes(const MoveTable& slice_conj) {
  // Conjugated edge orientations are a fixed permutation of the old ones plus a term that
  // depends only on which places hold slice edges, so the flip of S c S^-1 is
  // flip_part(flip, s) ^ slice_part(slice, s), both tabulated from a few thousand cubies.
  const CubieCube solved;
  std::vector<std::uint16_t> flip_part(std::size_t{kFlips} * kSyms);
  std::vector<std::uint16_t> slice_part(std::size_t{kSlices} * kSyms);
  for (int f = 0; f < kFlips; ++f) {
    CubieCube c;
    set_flip(c, f);
    for (int s = 0; s < kSyms; ++s) {
      flip_part[f * kSyms + s] =
          static_cast<std::uint16_t>(flip(conjugate(c, s)) ^ flip(conjugate(solved, s)));
    }
  }
  for (int sl = 0; sl < kSlices; ++sl) {
    CubieCube c;
    set_slice(c, sl);
    for (int s = 0; s < kSyms; ++s)
      slice_part[sl * kSyms + s] = static_cast<std::uint16_t>(flip(conjugate(c, s)));
  }
  return reduce_by_symmetry(kFlipSlices, [&](int raw, int s) {
    const int sl = raw / kFlips;
    const int fl = raw % kFlips;
    return flip_slice(flip_part[fl * kSyms + s] ^ slice_part[sl * kSyms + s],
                      slice_conj[sl * kSyms + s]);
  });
}

}  // namespace bimanip::cube
