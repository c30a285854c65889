#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/random_cube.hpp"

namespace bimanip::cube {
namespace {

// Chi-square statistic of observed bin counts against a uniform expectation.
double chi_square(const std::vector<int>& counts, int samples) {
  const double expected = static_cast<double>(samples) / static_cast<double>(counts.size());
  double chi2 = 0;
  for (int n : counts) chi2 += (n - expected) * (n - expected) / expected;
  return chi2;
}

// Upper 1e-4 quantile of chi-square with `df` degrees of freedom (Wilson-Hilferty).
double chi_square_limit(int df) {
  const double z = 3.719, k = df;
  const double t = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return k * t * t * t;
}

TEST(RandomCube, SeedReproducesAndDiffers) {
  EXPECT_EQ(random_cube(std::uint64_t{1}), random_cube(std::uint64_t{1}));
  EXPECT_NE(random_cube(std::uint64_t{1}), random_cube(std::uint64_t{2}));
  // Pinned: a seed's state must not change between versions, platforms or standard libraries
  // (the draws avoid std::uniform_int_distribution for this reason).
  EXPECT_EQ(to_facelets(random_cube(std::uint64_t{1})),
            "BUFBUDBRFRLLLRUURULBDDFUBDLDFFRDULLFRDDLLRUFRDFUBBFRBB");
}

TEST(RandomCube, EveryStateIsValid) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 2000; ++i) {
    const CubieCube c = random_cube(rng);
    ASSERT_NO_THROW(parse_facelets(to_facelets(c)));
  }
}

TEST(RandomCube, CoordinatesAreUniform) {
  constexpr int kSamples = 24000;
  std::mt19937_64 rng(2024);
  std::vector<int> corner0(24), edge0(24), first3(8 * 8 * 8), last_twist(3), last_flip(2),
      last_edge(12), parity(2), pair(8 * 12);
  for (int i = 0; i < kSamples; ++i) {
    const CubieCube c = random_cube(rng);
    ++corner0[c.cp[0] * 3 + c.co[0]];
    ++edge0[c.ep[0] * 2 + c.eo[0]];
    ++first3[(c.cp[0] * 8 + c.cp[1]) * 8 + c.cp[2]];
    ++last_twist[c.co[7]];  // forced by the sum: must still be uniform
    ++last_flip[c.eo[11]];
    ++last_edge[c.ep[11]];  // touched by the parity fix
    ++parity[c.corner_parity()];
    ++pair[c.cp[7] * 12 + c.ep[10]];
  }
  // Only 8*7*6 of the 512 first3 bins can be hit; drop the impossible ones.
  std::vector<int> first3_possible;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 8; ++c)
        if (a != b && b != c && a != c) first3_possible.push_back(first3[(a * 8 + b) * 8 + c]);
  const std::vector<std::pair<const char*, const std::vector<int>*>> coords{
      {"corner 0", &corner0},   {"edge 0", &edge0},           {"first 3 corners", &first3_possible},
      {"twist 7", &last_twist}, {"flip 11", &last_flip},      {"edge 11", &last_edge},
      {"parity", &parity},      {"corner 7 x edge 10", &pair}};
  for (const auto& [name, counts] : coords) {
    const int df = static_cast<int>(counts->size()) - 1;
    EXPECT_LT(chi_square(*counts, kSamples), chi_square_limit(df)) << name;
  }
}

}  // namespace
}  // namespace bimanip::cube
