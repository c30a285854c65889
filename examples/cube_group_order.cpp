// Example: the cube is a group. Repeats a move sequence until the cube is solved again and
// prints the sequence's order (R U has order 105; R U R' U' has order 6).

#include <bimanip/cube/cubie_cube.hpp>

#include <cstdio>

int main() {
  using namespace bimanip::cube;
  CubieCube ru;
  apply_face_turn(ru, Face::R, 1);
  apply_face_turn(ru, Face::U, 1);
  CubieCube c = ru;
  int order = 1;
  while (!c.is_solved()) {
    c *= ru;
    ++order;
  }
  std::printf("order of (R U): %d\n", order);
  return order == 105 ? 0 : 1;
}
