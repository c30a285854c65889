#include <gtest/gtest.h>

#include <set>

#include "bimanip/cube/random_cube.hpp"
#include "cube/coordinates.hpp"
#include "cube/flip_slice_classes.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

TEST(Symmetry, SixteenDistinctSymmetriesWithInverses) {
  std::set<std::pair<std::array<std::uint8_t, 8>, std::array<std::uint8_t, 12>>> seen;
  for (int s = 0; s < kSyms; ++s) {
    seen.insert({sym_cube(s).co, sym_cube(s).ep});
    EXPECT_TRUE(sym_multiply(sym_cube(s), sym_cube(sym_inverse(s))).is_solved()) << s;
  }
  EXPECT_TRUE(sym_cube(0).is_solved());
  EXPECT_EQ(seen.size(), 16U);
}

TEST(Symmetry, EachSymmetryConjugatesMovesToMovesKeepingTheUdAxis) {
  for (int s = 0; s < kSyms; ++s) {
    std::set<int> images;
    for (int m = 0; m < kMoves; ++m) {
      const int c = conjugate_move(s, m);
      EXPECT_EQ(conjugate(move_cube(m), s), move_cube(c)) << "sym " << s << " move " << m;
      images.insert(c);
      // D4h keeps the U-D axis: U/D turns stay U/D turns, so the phase-2 subgroup is kept.
      EXPECT_EQ(is_phase2_move(m), is_phase2_move(c)) << "sym " << s << " move " << m;
    }
    EXPECT_EQ(images.size(), std::size_t{kMoves}) << s;
  }
}

TEST(Symmetry, AxisRotationsMapMovesToMovesAndPhase1OfOtherAxes) {
  for (int k = 0; k < kAxes; ++k) {
    std::set<int> faces;
    for (int m = 0; m < kMoves; ++m) {
      EXPECT_EQ(rotate_axis(move_cube(m), k), move_cube(rotate_axis_move(k, m)));
      if (move_face(m) == 0) faces.insert(move_face(rotate_axis_move(k, m)));
    }
    EXPECT_EQ(faces.size(), 1U);
  }
  // U goes to three different axes.
  EXPECT_NE(rotate_axis_move(1, 0) / 3 % 3, rotate_axis_move(2, 0) / 3 % 3);
}

TEST(Symmetry, ConjugationIsAHomomorphism) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const CubieCube a = random_cube(rng);
    const CubieCube b = random_cube(rng);
    for (int s = 0; s < kSyms; ++s)
      EXPECT_EQ(conjugate(a * b, s), conjugate(a, s) * conjugate(b, s));
  }
}

TEST(Symmetry, ClassTablesMapEachCoordinateToItsRepresentative) {
  const SolverTables& t = solver_tables();
  EXPECT_EQ(t.corner_perm_classes.count(), 2768);  // Kociemba's count of corner-permutation classes
  EXPECT_EQ(t.ud_edge_perm_classes.count(), 2768);
  EXPECT_EQ(t.flip_slice_classes.count(), kFlipSliceClasses);  // Kociemba's count: 64430
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    CubieCube c = random_cube(rng);
    const int cp = corner_perm(c);
    const int s = t.corner_perm_classes.sym_of(cp);
    EXPECT_EQ(corner_perm(conjugate(c, s)),
              t.corner_perm_classes.rep[t.corner_perm_classes.class_of(cp)]);
    // The flip-slice pair reaches its representative by the class's symmetry, computed without
    // cubies in the table build and checked here on cubies.
    const int fs = flip_slice(flip(c), slice(c));
    const int fss = t.flip_slice_classes.sym_of(fs);
    const CubieCube conj = conjugate(c, fss);
    EXPECT_EQ(flip_slice(flip(conj), slice(conj)),
              static_cast<int>(t.flip_slice_classes.rep[t.flip_slice_classes.class_of(fs)]));
    for (int s2 = 0; s2 < kSyms; ++s2) {
      const CubieCube c2 = conjugate(c, s2);
      EXPECT_EQ(t.twist_conj[twist(c) * kSyms + s2], twist(c2));
      EXPECT_EQ(t.slice_conj[slice(c) * kSyms + s2], slice(c2));
      EXPECT_EQ(t.flip_slice_classes.class_of(flip_slice(flip(c2), slice(c2))),
                t.flip_slice_classes.class_of(fs));
    }
  }
}

}  // namespace
}  // namespace bimanip::cube
