#include "bimanip/cube/cubie_cube.hpp"

#include <stdexcept>

namespace bimanip::cube {
namespace {

constexpr std::array<std::string_view, kCorners> kCornerNames{"URF", "UFL", "ULB", "UBR",
                                                              "DFR", "DLF", "DBL", "DRB"};
constexpr std::array<std::string_view, kEdges> kEdgeNames{"UR", "UF", "UL", "UB", "DR", "DF",
                                                          "DL", "DB", "FR", "FL", "BL", "BR"};

// The six clockwise face turns at cubie level (the standard tables of the two-phase literature).
const std::array<CubieCube, kFaces> kFaceTurns{{
    // U
    {{UBR, URF, UFL, ULB, DFR, DLF, DBL, DRB},
     {0, 0, 0, 0, 0, 0, 0, 0},
     {UB, UR, UF, UL, DR, DF, DL, DB, FR, FL, BL, BR},
     {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
    // R
    {{DFR, UFL, ULB, URF, DRB, DLF, DBL, UBR},
     {2, 0, 0, 1, 1, 0, 0, 2},
     {FR, UF, UL, UB, BR, DF, DL, DB, DR, FL, BL, UR},
     {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
    // F
    {{UFL, DLF, ULB, UBR, URF, DFR, DBL, DRB},
     {1, 2, 0, 0, 2, 1, 0, 0},
     {UR, FL, UL, UB, DR, FR, DL, DB, UF, DF, BL, BR},
     {0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0}},
    // D
    {{URF, UFL, ULB, UBR, DLF, DBL, DRB, DFR},
     {0, 0, 0, 0, 0, 0, 0, 0},
     {UR, UF, UL, UB, DF, DL, DB, DR, FR, FL, BL, BR},
     {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
    // L
    {{URF, ULB, DBL, UBR, DFR, UFL, DLF, DRB},
     {0, 1, 2, 0, 0, 2, 1, 0},
     {UR, UF, BL, UB, DR, DF, FL, DB, FR, UL, DL, BR},
     {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
    // B
    {{URF, UFL, UBR, DRB, DFR, DLF, ULB, DBL},
     {0, 0, 1, 2, 0, 0, 2, 1},
     {UR, UF, UL, BR, DR, DF, DL, BL, FR, FL, UB, DB},
     {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1}},
}};

template <std::size_t N>
int permutation_parity(const std::array<std::uint8_t, N>& perm) {
  int inversions = 0;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j) inversions += perm[i] > perm[j] ? 1 : 0;
  return inversions % 2;
}

}  // namespace

std::string_view corner_name(int corner) {
  return kCornerNames.at(static_cast<std::size_t>(corner));
}
std::string_view edge_name(int edge) { return kEdgeNames.at(static_cast<std::size_t>(edge)); }
char face_letter(Face face) { return "URFDLB"[static_cast<int>(face)]; }

CubieCube CubieCube::operator*(const CubieCube& b) const {
  CubieCube r;
  for (int i = 0; i < kCorners; ++i) {
    r.cp[i] = cp[b.cp[i]];
    r.co[i] = static_cast<std::uint8_t>((co[b.cp[i]] + b.co[i]) % 3);
  }
  for (int i = 0; i < kEdges; ++i) {
    r.ep[i] = ep[b.ep[i]];
    r.eo[i] = static_cast<std::uint8_t>((eo[b.ep[i]] + b.eo[i]) % 2);
  }
  return r;
}

CubieCube CubieCube::inverse() const {
  CubieCube r;
  for (int i = 0; i < kCorners; ++i) {
    r.cp[cp[i]] = static_cast<std::uint8_t>(i);
  }
  for (int i = 0; i < kCorners; ++i) r.co[i] = static_cast<std::uint8_t>((3 - co[r.cp[i]]) % 3);
  for (int i = 0; i < kEdges; ++i) r.ep[ep[i]] = static_cast<std::uint8_t>(i);
  for (int i = 0; i < kEdges; ++i) r.eo[i] = eo[r.ep[i]];
  return r;
}

int CubieCube::corner_parity() const { return permutation_parity(cp); }
int CubieCube::edge_parity() const { return permutation_parity(ep); }

const CubieCube& face_turn(Face face) { return kFaceTurns.at(static_cast<std::size_t>(face)); }

void apply_face_turn(CubieCube& cube, Face face, int quarter_turns) {
  if (quarter_turns < 1 || quarter_turns > 3)
    throw std::invalid_argument("apply_face_turn: quarter_turns must be 1, 2 or 3");
  for (int k = 0; k < quarter_turns; ++k) cube *= face_turn(face);
}

}  // namespace bimanip::cube
