#include "cube/coordinates.hpp"

#include <algorithm>
#include <stdexcept>

namespace bimanip::cube {
namespace {

constexpr int binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  int r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

constexpr int factorial(int n) { return n <= 1 ? 1 : n * factorial(n - 1); }

// Lehmer rank of the permutation p[0..n) of the values base..base+n.
int perm_rank(const std::uint8_t* p, int n) {
  int rank = 0;
  for (int i = 0; i < n; ++i) {
    int smaller = 0;
    for (int j = i + 1; j < n; ++j) smaller += p[j] < p[i] ? 1 : 0;
    rank = rank * (n - i) + smaller;
  }
  return rank;
}

void perm_unrank(std::uint8_t* p, int n, int rank, int base) {
  std::array<int, 12> digits{};
  for (int i = n - 1; i >= 0; --i) {
    digits[i] = rank % (n - i);
    rank /= n - i;
  }
  std::array<bool, 12> used{};
  for (int i = 0; i < n; ++i) {
    int k = digits[i];
    int v = 0;
    while (used[v] || k > 0) {
      if (!used[v]) --k;
      ++v;
    }
    used[v] = true;
    p[i] = static_cast<std::uint8_t>(base + v);
  }
}

void check_range(int value, int size, const char* what) {
  if (value < 0 || value >= size)
    throw std::out_of_range(std::string(what) + " coordinate out of range");
}

std::array<CubieCube, kMoves> make_move_cubes() {
  std::array<CubieCube, kMoves> cubes;
  for (int m = 0; m < kMoves; ++m) apply(cubes[m], move_turn(m));
  return cubes;
}

}  // namespace

const CubieCube& move_cube(int m) {
  static const std::array<CubieCube, kMoves> cubes = make_move_cubes();
  return cubes[static_cast<std::size_t>(m)];
}

int twist(const CubieCube& c) {
  int t = 0;
  for (int i = 0; i < kCorners - 1; ++i) t = 3 * t + c.co[i];
  return t;
}

int flip(const CubieCube& c) {
  int f = 0;
  for (int i = 0; i < kEdges - 1; ++i) f = 2 * f + c.eo[i];
  return f;
}

// Rank of the set of the 4 places (of n) holding pieces numbered >= first; 0 when they are the
// last four places, as in the solved cube.
int comb_rank(const std::uint8_t* p, int n, int first) {
  int a = 0;
  int x = 0;
  for (int j = n - 1; j >= 0; --j) {
    if (p[j] >= first) a += binomial(n - 1 - j, ++x);
  }
  return a;
}

// Inverse of comb_rank: pieces first.. first+3 at the chosen places, the others in order elsewhere.
void comb_unrank(std::uint8_t* p, int n, int first, int value) {
  constexpr std::uint8_t kNone = 0xFF;
  std::fill(p, p + n, kNone);
  int x = 4;
  for (int j = 0; j < n; ++j) {
    const int b = binomial(n - 1 - j, x);
    if (x > 0 && value - b >= 0) {
      p[j] = static_cast<std::uint8_t>(first + 4 - x);
      value -= b;
      --x;
    }
  }
  std::uint8_t other = 0;
  for (int j = 0; j < n; ++j) {
    if (p[j] == kNone) p[j] = other++;
  }
}

int slice(const CubieCube& c) { return comb_rank(c.ep.data(), kEdges, FR); }
int corner_comb(const CubieCube& c) { return comb_rank(c.cp.data(), kCorners, DFR); }
int ud_edge_comb(const CubieCube& c) { return comb_rank(c.ep.data(), 8, DR); }

int corner_perm(const CubieCube& c) { return perm_rank(c.cp.data(), kCorners); }
int ud_edge_perm(const CubieCube& c) { return perm_rank(c.ep.data(), 8); }
int slice_perm(const CubieCube& c) { return perm_rank(c.ep.data() + 8, 4); }

void set_twist(CubieCube& c, int value) {
  check_range(value, kTwists, "twist");
  int sum = 0;
  for (int i = kCorners - 2; i >= 0; --i) {
    c.co[i] = static_cast<std::uint8_t>(value % 3);
    sum += value % 3;
    value /= 3;
  }
  c.co[kCorners - 1] = static_cast<std::uint8_t>((3 - sum % 3) % 3);
}

void set_flip(CubieCube& c, int value) {
  check_range(value, kFlips, "flip");
  int sum = 0;
  for (int i = kEdges - 2; i >= 0; --i) {
    c.eo[i] = static_cast<std::uint8_t>(value % 2);
    sum += value % 2;
    value /= 2;
  }
  c.eo[kEdges - 1] = static_cast<std::uint8_t>(sum % 2);
}

void set_slice(CubieCube& c, int value) {
  check_range(value, kSlices, "slice");
  comb_unrank(c.ep.data(), kEdges, FR, value);
}

void set_corner_comb(CubieCube& c, int value) {
  check_range(value, kCombs, "corner combination");
  comb_unrank(c.cp.data(), kCorners, DFR, value);
}

void set_ud_edge_comb(CubieCube& c, int value) {
  check_range(value, kCombs, "UD-edge combination");
  comb_unrank(c.ep.data(), 8, DR, value);
  for (int i = 8; i < kEdges; ++i) c.ep[i] = static_cast<std::uint8_t>(i);
}

void set_corner_perm(CubieCube& c, int value) {
  check_range(value, kCornerPerms, "corner permutation");
  perm_unrank(c.cp.data(), kCorners, value, 0);
}

void set_ud_edge_perm(CubieCube& c, int value) {
  check_range(value, kUdEdgePerms, "UD-edge permutation");
  perm_unrank(c.ep.data(), 8, value, 0);
  for (int i = 8; i < kEdges; ++i) c.ep[i] = static_cast<std::uint8_t>(i);
}

void set_slice_perm(CubieCube& c, int value) {
  check_range(value, kSlicePerms, "slice permutation");
  perm_unrank(c.ep.data() + 8, 4, value, 8);
}

static_assert(factorial(8) == kCornerPerms && binomial(12, 4) == kSlices);

}  // namespace bimanip::cube
