#include "cube/symmetry.hpp"

#include <stdexcept>

#include "cube/coordinates.hpp"

namespace bimanip::cube {
namespace {

using Cube = CubieCube;

// The generators at cubie level (Kociemba's tables).
const Cube kRotF2{{DLF, DFR, DRB, DBL, UFL, URF, UBR, ULB},
                  {0, 0, 0, 0, 0, 0, 0, 0},
                  {DL, DF, DR, DB, UL, UF, UR, UB, FL, FR, BR, BL},
                  {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
const Cube kRotU4{{UBR, URF, UFL, ULB, DRB, DFR, DLF, DBL},
                  {0, 0, 0, 0, 0, 0, 0, 0},
                  {UB, UR, UF, UL, DB, DR, DF, DL, BR, FR, FL, BL},
                  {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1}};
const Cube kMirrLR2{{UFL, URF, UBR, ULB, DLF, DFR, DRB, DBL},
                    {3, 3, 3, 3, 3, 3, 3, 3},
                    {UL, UF, UR, UB, DL, DF, DR, DB, FL, FR, BR, BL},
                    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
const Cube kRotURF3{{URF, DFR, DLF, UFL, UBR, DRB, DBL, ULB},
                    {1, 2, 1, 2, 2, 1, 2, 1},
                    {UF, FR, DF, FL, UB, BR, DB, BL, UR, DR, DL, UL},
                    {1, 0, 1, 0, 1, 0, 1, 0, 1, 1, 1, 1}};

int find_move(const Cube& c) {
  for (int m = 0; m < kMoves; ++m) {
    if (move_cube(m) == c) return m;
  }
  throw std::logic_error("symmetry: conjugate of a face turn is not a face turn");
}

struct SymData {
  std::array<Cube, kSyms> cubes;
  std::array<int, kSyms> inverse{};
  std::array<std::array<std::uint8_t, kMoves>, kSyms> move_conj{};
  std::array<Cube, kAxes> axis;      // R^k
  std::array<Cube, kAxes> axis_inv;  // R^-k
  std::array<std::array<std::uint8_t, kMoves>, kAxes> axis_move{};

  SymData() {
    Cube c;
    int idx = 0;
    for (int f2 = 0; f2 < 2; ++f2) {
      for (int u4 = 0; u4 < 4; ++u4) {
        for (int lr2 = 0; lr2 < 2; ++lr2) {
          cubes[idx++] = c;
          c = sym_multiply(c, kMirrLR2);
        }
        c = sym_multiply(c, kRotU4);
      }
      c = sym_multiply(c, kRotF2);
    }
    for (int s = 0; s < kSyms; ++s) {
      for (int t = 0; t < kSyms; ++t) {
        if (sym_multiply(cubes[s], cubes[t]).is_solved()) inverse[s] = t;
      }
    }
    for (int s = 0; s < kSyms; ++s) {
      for (int m = 0; m < kMoves; ++m) {
        const Cube conj = sym_multiply(sym_multiply(cubes[s], move_cube(m)), cubes[inverse[s]]);
        move_conj[s][m] = static_cast<std::uint8_t>(find_move(conj));
      }
    }
    axis[0] = axis_inv[0] = Cube{};
    axis[1] = kRotURF3;
    axis[2] = kRotURF3 * kRotURF3;
    axis_inv[1] = axis[2];
    axis_inv[2] = axis[1];
    for (int k = 0; k < kAxes; ++k) {
      for (int m = 0; m < kMoves; ++m) {
        axis_move[k][m] =
            static_cast<std::uint8_t>(find_move(axis[k] * move_cube(m) * axis_inv[k]));
      }
    }
  }
};

const SymData& sym_data() {
  static const SymData data;
  return data;
}

}  // namespace

CubieCube sym_multiply(const CubieCube& a, const CubieCube& b) {
  CubieCube r;
  for (int i = 0; i < kCorners; ++i) {
    r.cp[i] = a.cp[b.cp[i]];
    const int oa = a.co[b.cp[i]];
    const int ob = b.co[i];
    int o = 0;
    if (oa < 3 && ob < 3) {
      o = (oa + ob) % 3;
    } else if (oa < 3) {  // b reflected
      o = oa + ob;
      if (o >= 6) o -= 3;
    } else if (ob < 3) {  // a reflected
      o = oa - ob;
      if (o < 3) o += 3;
    } else {  // both reflected: the product is a rotation
      o = oa - ob;
      if (o < 0) o += 3;
    }
    r.co[i] = static_cast<std::uint8_t>(o);
  }
  for (int i = 0; i < kEdges; ++i) {
    r.ep[i] = a.ep[b.ep[i]];
    r.eo[i] = static_cast<std::uint8_t>((a.eo[b.ep[i]] + b.eo[i]) % 2);
  }
  return r;
}

const CubieCube& sym_cube(int s) { return sym_data().cubes.at(static_cast<std::size_t>(s)); }
int sym_inverse(int s) { return sym_data().inverse.at(static_cast<std::size_t>(s)); }

CubieCube conjugate(const CubieCube& c, int s) {
  const SymData& d = sym_data();
  return sym_multiply(sym_multiply(d.cubes[s], c), d.cubes[d.inverse[s]]);
}

int conjugate_move(int s, int m) { return sym_data().move_conj[s][m]; }

CubieCube rotate_axis(const CubieCube& c, int k) {
  const SymData& d = sym_data();
  return d.axis[k] * c * d.axis_inv[k];
}

int rotate_axis_move(int k, int m) { return sym_data().axis_move[k][m]; }

const CubieCube& axis_rotation(int k) { return sym_data().axis.at(static_cast<std::size_t>(k)); }
const CubieCube& axis_rotation_inverse(int k) {
  return sym_data().axis_inv.at(static_cast<std::size_t>(k));
}

}  // namespace bimanip::cube
