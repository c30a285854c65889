#pragma once
// Helpers shared by the solver tests: seeded scrambles of a given length.

#include <random>
#include <vector>

#include "cube/coordinates.hpp"

namespace bimanip::cube::test {

// `length` random canonical face turns (no face twice in a row) and the cube they make.
inline std::vector<FaceTurn> random_scramble(std::mt19937_64& rng, int length) {
  std::vector<FaceTurn> turns;
  int last = -1;
  while (static_cast<int>(turns.size()) < length) {
    const int m = static_cast<int>(rng() % kMoves);
    if (!allowed_after(move_face(m), last)) continue;
    turns.push_back(move_turn(m));
    last = move_face(m);
  }
  return turns;
}

inline CubieCube apply_all(const std::vector<FaceTurn>& turns, CubieCube c = {}) {
  for (FaceTurn t : turns) apply(c, t);
  return c;
}

}  // namespace bimanip::cube::test
