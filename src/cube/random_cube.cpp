#include "bimanip/cube/random_cube.hpp"

#include <utility>

namespace bimanip::cube {
namespace {

// Uniform in [0, n) by rejection (std::uniform_int_distribution differs between libraries).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t reject_under = (0 - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= reject_under) return r % n;
  }
}

template <std::size_t N>
void shuffle(std::array<std::uint8_t, N>& a, std::mt19937_64& rng) {
  for (std::size_t i = N - 1; i > 0; --i) std::swap(a[i], a[below(rng, i + 1)]);
}

// Uniform orientations 0..mod-1 with a sum of 0 mod `mod`: the last one is forced.
template <std::size_t N>
void orient(std::array<std::uint8_t, N>& o, int mod, std::mt19937_64& rng) {
  int sum = 0;
  for (std::size_t i = 0; i + 1 < N; ++i) {
    o[i] = static_cast<std::uint8_t>(below(rng, static_cast<std::uint64_t>(mod)));
    sum += o[i];
  }
  o[N - 1] = static_cast<std::uint8_t>((mod - sum % mod) % mod);
}

}  // namespace

CubieCube random_cube(std::mt19937_64& rng) {
  CubieCube c;
  shuffle(c.cp, rng);
  shuffle(c.ep, rng);
  // Swapping two edges is a bijection between odd and even edge permutations, so fixing the
  // parity this way keeps the edge permutation uniform given the corners.
  if (c.corner_parity() != c.edge_parity()) std::swap(c.ep[10], c.ep[11]);
  orient(c.co, 3, rng);
  orient(c.eo, 2, rng);
  return c;
}

CubieCube random_cube(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return random_cube(rng);
}

}  // namespace bimanip::cube
