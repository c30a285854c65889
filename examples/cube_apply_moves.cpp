// Example: read a cube from its 54 facelets, turn it, print the stickers, and undo the turns.
//   cube_apply_moves [FACELETS [MOVES]]
// FACELETS may use face letters (URFDLB) or colour letters: the centres name the colours.

#include <bimanip/cube/facelet_cube.hpp>
#include <bimanip/cube/move.hpp>
#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  using namespace bimanip::cube;
  // The cube "3x3x3-random-01" of rubiks-color-resolver's test data (a real cube read by a
  // camera), written in colour letters: white up, red right, green front, yellow, orange, blue.
  const std::string facelets =
      argc > 1 ? argv[1] : "YWRWWOYBRGYGORROGBROWWGGWGGORWYYYRRYOBBYOOBBBYGGBBROWW";
  const std::string moves = argc > 2 ? argv[2] : "(R U R' U')2 M2 Uw x";
  try {
    FaceletCube cube = FaceletCube::parse(facelets);
    const auto sequence = parse_moves(moves);
    std::printf("start   %s\nmoves   %s\n", std::string(cube.str()).c_str(),
                format_moves(sequence).c_str());
    apply_moves(cube, sequence);
    std::printf("after   %s\n", std::string(cube.str()).c_str());
    apply_moves(cube, inverse(sequence));
    std::printf("undone  %s\n", std::string(cube.str()).c_str());
    return cube.str() == facelets ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
