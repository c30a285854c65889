#pragma once
// Singmaster / WCA move notation as cubers type it, and applying moves to cubes.
//   outer faces  U R F D L B      wide  Uw Rw ... or u r ...   slices  M E S   rotations  x y z
//   suffixes     (none) 2 '  with 2' and '2 tolerated (R2' = R2); ’ is read as '
//   groups       (R U R' U')3, (R U)' ; whitespace between tokens optional ("RUR'U'")
// M turns like L, E like D, S like F; x like R, y like U, z like F.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/cube/facelet_cube.hpp"

namespace bimanip::cube {

enum class MoveKind : std::uint8_t {
  U,
  R,
  F,
  D,
  L,
  B,  // outer faces, as Face
  Uw,
  Rw,
  Fw,
  Dw,
  Lw,
  Bw,  // face plus the middle layer behind it
  M,
  E,
  S,  // middle slices
  X,
  Y,
  Z,  // whole-cube rotations
};
inline constexpr int kMoveKinds = 18;

struct Move {
  MoveKind kind = MoveKind::U;
  std::uint8_t quarter_turns = 1;  // clockwise quarter turns: 1, 2 or 3 (= ')
  bool operator==(const Move&) const = default;
};

// Longest sequence parse_moves() accepts once groups are expanded (guards "((R)99)99...").
inline constexpr std::size_t kMaxParsedMoves = 100000;

// Parses a move sequence; throws std::invalid_argument naming the token and its index
// ("unknown move 'Q' at token 3 (character 5)").
std::vector<Move> parse_moves(std::string_view text);
// Parses a sequence of outer-face turns only (what solvers consume and produce).
std::vector<FaceTurn> parse_face_turns(std::string_view text);

std::string format_move(Move move);                         // "R", "Uw2", "M'", "x"
std::string format_moves(std::span<const Move> moves);      // "R U2 F'"
std::string format_moves(std::span<const FaceTurn> turns);  // "R U2 F'"

// The sequence that undoes `moves`: reversed, each move inverted.
std::vector<Move> inverse(std::span<const Move> moves);
std::vector<FaceTurn> inverse(std::span<const FaceTurn> turns);

inline Move to_move(FaceTurn t) { return {static_cast<MoveKind>(t.face), t.quarter_turns}; }
[[nodiscard]] constexpr bool is_face_turn(Move m) { return m.kind <= MoveKind::B; }
// Throws std::invalid_argument naming the first move that is not an outer-face turn.
std::vector<FaceTurn> to_face_turns(std::span<const Move> moves);

// Applies moves to the stickers (centres move with slices, wide moves and rotations).
// Sequences go through apply_moves, not apply: ADL would pick std::apply for a std::vector.
void apply(FaceletCube& cube, const Move& move);
void apply_moves(FaceletCube& cube, std::span<const Move> moves);
// Applies outer-face turns to a cubie state; throws std::invalid_argument (and leaves `cube`
// unchanged) if a move turns a middle layer, since a CubieCube keeps its centres fixed.
void apply_moves(CubieCube& cube, std::span<const Move> moves);
// Applies a solver's output (e.g. to verify a solution).
void apply_moves(CubieCube& cube, std::span<const FaceTurn> turns);

}  // namespace bimanip::cube
