#include <gtest/gtest.h>

#include <random>

#include "bimanip/robot/capsule.hpp"

namespace bimanip::robot {
namespace {

using V = Eigen::Vector3d;

TEST(Capsule, SegmentDistanceKnownCases) {
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1, 0)), 1.0,
              1e-12);  // parallel
  EXPECT_NEAR(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 2), V(0, 1, 2)), 2.0,
              1e-12);  // crossing
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(1, 0, 0), V(3, 0, 0), V(4, 0, 0)), 2.0,
              1e-12);  // collinear
  EXPECT_NEAR(segment_distance(V(0, 0, 0), V(0, 0, 0), V(0, 3, 4), V(0, 3, 4)), 5.0,
              1e-12);  // points
  EXPECT_NEAR(clearance({V(0, 0, 0), V(1, 0, 0), 0.1}, {V(0, 0.15, 0), V(1, 0.15, 0), 0.1}), -0.05,
              1e-12);
}

TEST(Capsule, MatchesDenseSampling) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const V p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    const V q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    double sampled = INFINITY;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        sampled = std::min(
            sampled, ((p0 + (p1 - p0) * (i / 200.0)) - (q0 + (q1 - q0) * (j / 200.0))).norm());
    const double exact = segment_distance(p0, p1, q0, q1);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GT(exact, sampled - 0.02);
  }
}

}  // namespace
}  // namespace bimanip::robot
