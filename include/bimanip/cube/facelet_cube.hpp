#pragma once
// The cube as 54 stickers: the facelet string in URFDLB order (U1..U9, R1..R9, F1..F9, D1..D9,
// L1..L9, B1..B9), each face row-major as in the usual net (U seen from above with B at the top,
// the side faces with U at the top, D from below with F at the top). Corner and edge facelets are
// Kociemba's (URF corner = U9 R1 F3, FR edge = F6 R4, ...), so strings agree with his solver.
//
// Letters are colours named by the centres: a string may use the face letters U R F D L B or any
// six letters (W Y R O G B, ...); each sticker is relabelled to the face whose centre it matches.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "bimanip/cube/cube_error.hpp"
#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {

struct Move;  // move.hpp

inline constexpr int kFacelets = 54;

// 0-based index of facelet `number` (1..9) of `face`: facelet_index(Face::R, 4) is R4 = 12.
constexpr int facelet_index(Face face, int number) {
  return static_cast<int>(face) * 9 + number - 1;
}
// The name of facelet `index` (0..53), e.g. "R4".
std::string facelet_name(int index);
// Index of the centre facelet of `face` (U5, R5, ...).
constexpr int centre_index(Face face) { return facelet_index(face, 5); }

// Validates a facelet string and returns its cubie state; throws CubeError with the first fault,
// checked in the order of CubeFault. Nothing is stripped: a space or newline is a fault.
// Does not allocate unless it throws.
CubieCube parse_facelets(std::string_view facelets);

// The facelet string of a cubie state, in face letters with the centres at home.
// Throws std::invalid_argument if `cube` holds out-of-range entries.
std::string to_facelets(const CubieCube& cube);

// The 54 stickers, centres included, as letters; always a valid cube. Unlike CubieCube it keeps
// the centres where moves put them (slices, wide moves, rotations) and the input's own letters.
class FaceletCube {
 public:
  FaceletCube() : FaceletCube(CubieCube{}) {}
  // Stickers in face letters, centres at home.
  explicit FaceletCube(const CubieCube& cube);
  // Validates like parse_facelets() and keeps the letters as given.
  static FaceletCube parse(std::string_view facelets);

  [[nodiscard]] std::string_view str() const { return {stickers_.data(), stickers_.size()}; }
  [[nodiscard]] char operator[](int index) const {
    return stickers_[static_cast<std::size_t>(index)];
  }
  // The cubie state, seen with the current centres as the faces.
  [[nodiscard]] CubieCube to_cubie() const { return parse_facelets(str()); }
  bool operator==(const FaceletCube&) const = default;

 private:
  // Sticker i goes to position to[i]; only moves (move.hpp) call it, with the permutation
  // derived from the geometry of a turn, so the cube stays valid.
  void permute(const std::array<std::uint8_t, kFacelets>& to);
  friend void apply(FaceletCube& cube, const Move& move);

  std::array<char, kFacelets> stickers_{};
};

}  // namespace bimanip::cube
