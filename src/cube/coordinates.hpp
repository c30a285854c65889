#pragma once
// Integer coordinates of a CubieCube, the state variables of the two-phase algorithm, and the
// numbering of the 18 face turns the searches use. Conventions follow Kociemba, so that
// twist/flip/slice of the solved cube are 0 and phase 2 is the subgroup <U,D,R2,L2,F2,B2>.

#include <array>
#include <cstdint>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::cube {

inline constexpr int kTwists = 2187;        // 3^7 corner orientations
inline constexpr int kFlips = 2048;         // 2^11 edge orientations
inline constexpr int kSlices = 495;         // C(12,4) positions of the four UD-slice edges
inline constexpr int kCornerPerms = 40320;  // 8!
inline constexpr int kUdEdgePerms = 40320;  // 8! (phase 2: U and D layer edges)
inline constexpr int kSlicePerms = 24;      // 4! (phase 2: edges inside the UD slice)
inline constexpr int kCombs = 70;  // C(8,4) (phase 2: which 4 of 8 places hold D-layer pieces)

// Move m = 3 * face + (quarter_turns - 1), faces in URFDLB order: 0 = U, 1 = U2, 2 = U', 3 = R ...
inline constexpr int kMoves = 18;
inline constexpr int kPhase2Moves = 10;
// The phase-2 moves U U2 U' D D2 D' R2 L2 F2 B2 as move indices.
inline constexpr std::array<std::uint8_t, kPhase2Moves> kPhase2MoveList{0,  1, 2,  9, 10,
                                                                        11, 4, 13, 7, 16};

constexpr int move_face(int m) { return m / 3; }
constexpr int move_power(int m) { return m % 3 + 1; }
constexpr FaceTurn move_turn(int m) {
  return FaceTurn{static_cast<Face>(m / 3), static_cast<std::uint8_t>(m % 3 + 1)};
}
constexpr int move_index(FaceTurn t) { return 3 * static_cast<int>(t.face) + t.quarter_turns - 1; }
constexpr int inverse_move(int m) { return m - m % 3 + (2 - m % 3); }
// True if m is one of the phase-2 generators (a turn of U or D, or a half turn).
constexpr bool is_phase2_move(int m) { return m / 3 == 0 || m / 3 == 3 || m % 3 == 1; }
// Canonical sequences: never the same face twice in a row, and of two opposite faces in a row
// only the order U-D, R-L, F-B (they commute). Cuts the branching factor from 18 to ~13.3.
constexpr bool allowed_after(int face, int last_face) {
  return last_face < 0 || (face != last_face && face != last_face - 3);
}

// The cubie cube of move m.
const CubieCube& move_cube(int m);

int twist(const CubieCube& c);
int flip(const CubieCube& c);
int slice(const CubieCube& c);
int corner_perm(const CubieCube& c);
int ud_edge_perm(const CubieCube& c);  // valid only in phase 2 (UD edges in the U and D layers)
int slice_perm(const CubieCube& c);    // valid only in phase 2 (slice edges in the slice)
// Phase 2: which four of the eight U/D-layer places hold D-layer corners (edges). These tie the
// corners to the edges in the phase-2 pruning tables.
int corner_comb(const CubieCube& c);
int ud_edge_comb(const CubieCube& c);

// Setters change only the part of the cube the coordinate describes (orientation setters keep
// the permutation, permutation setters keep the orientation); used to build the move tables.
void set_twist(CubieCube& c, int value);
void set_flip(CubieCube& c, int value);
void set_slice(CubieCube& c, int value);
void set_corner_perm(CubieCube& c, int value);
void set_ud_edge_perm(CubieCube& c, int value);
void set_slice_perm(CubieCube& c, int value);
void set_corner_comb(CubieCube& c, int value);
void set_ud_edge_comb(CubieCube& c, int value);

}  // namespace bimanip::cube
