#pragma once
// Uniformly random cube states (each of the 43,252,003,274,489,856,000 equally likely).
// Draws are made from std::mt19937_64 with our own unbiased bounded integers, so a seed gives
// the same cube on every platform and standard library.

#include <cstdint>
#include <random>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {

// Uniform corner and edge permutations of equal parity, uniform twists and flips whose sums
// are 0 mod 3 and 0 mod 2. Advances `rng`.
CubieCube random_cube(std::mt19937_64& rng);
// The same from a fresh generator seeded with `seed`.
CubieCube random_cube(std::uint64_t seed);

}  // namespace bimanip::cube
