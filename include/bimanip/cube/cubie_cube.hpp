#pragma once
// The cube at cubie level: where each of the 8 corners and 12 edges is, and how it is twisted.
// Numbering and orientation conventions are Kociemba's (the ones min2phase and `kociemba` use),
// so facelet strings and move tables agree with the rest of the field.

#include <array>
#include <cstdint>
#include <string_view>

namespace bimanip::cube {

enum class Face : std::uint8_t { U, R, F, D, L, B };
inline constexpr int kFaces = 6;
// The six faces in URFDLB order (Face's own order), for loops over faces.
inline constexpr std::array<Face, kFaces> kAllFaces{Face::U, Face::R, Face::F,
                                                    Face::D, Face::L, Face::B};
// A face as an index 0..5 (URFDLB), for arrays indexed by face and facelet index 9 * face + i.
constexpr int face_ordinal(Face face) { return static_cast<int>(face); }

// Corner and edge slots, in Kociemba's order.
enum Corner : std::uint8_t { URF, UFL, ULB, UBR, DFR, DLF, DBL, DRB };
enum Edge : std::uint8_t { UR, UF, UL, UB, DR, DF, DL, DB, FR, FL, BL, BR };
inline constexpr int kCorners = 8;
inline constexpr int kEdges = 12;

std::string_view corner_name(int corner);
std::string_view edge_name(int edge);
char face_letter(Face face);

// cp[i]: which corner cubie sits in slot i; co[i]: its twist (0..2, clockwise).
// ep[i]: which edge cubie sits in slot i; eo[i]: its flip (0..1).
struct CubieCube {
  std::array<std::uint8_t, kCorners> cp{URF, UFL, ULB, UBR, DFR, DLF, DBL, DRB};
  std::array<std::uint8_t, kCorners> co{};
  std::array<std::uint8_t, kEdges> ep{UR, UF, UL, UB, DR, DF, DL, DB, FR, FL, BL, BR};
  std::array<std::uint8_t, kEdges> eo{};

  static CubieCube solved() { return {}; }

  // The cube after first applying *this and then `other` (the group product this * other).
  [[nodiscard]] CubieCube operator*(const CubieCube& other) const;
  CubieCube& operator*=(const CubieCube& other) { return *this = *this * other; }
  [[nodiscard]] CubieCube inverse() const;

  [[nodiscard]] bool is_solved() const { return *this == CubieCube{}; }
  bool operator==(const CubieCube&) const = default;

  // Permutation parities (0 even, 1 odd); a real cube has equal corner and edge parity.
  [[nodiscard]] int corner_parity() const;
  [[nodiscard]] int edge_parity() const;
};

// One outer-face turn of the half-turn metric: `quarter_turns` clockwise quarter turns
// (1 = "R", 2 = "R2", 3 = "R'"). Solvers produce sequences of these; the notation layer
// (move.hpp) parses and prints them along with slices, wide moves and rotations.
struct FaceTurn {
  Face face = Face::U;
  std::uint8_t quarter_turns = 1;
  bool operator==(const FaceTurn&) const = default;
};

// The clockwise quarter turn of one face, as a cubie cube.
const CubieCube& face_turn(Face face);

// Applies `quarter_turns` (1, 2 or 3 = counter-clockwise) clockwise quarter turns of `face`.
void apply_face_turn(CubieCube& cube, Face face, int quarter_turns);
inline void apply(CubieCube& cube, FaceTurn turn) {
  apply_face_turn(cube, turn.face, turn.quarter_turns);
}

}  // namespace bimanip::cube
