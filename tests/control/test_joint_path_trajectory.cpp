// The via-point path: through its points without stopping, within the joints' limits.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bimanip/control/joint_path_trajectory.hpp"

namespace bimanip::control {
namespace {

JointVector limits(double x) { return JointVector::Constant(x); }

JointVector q(double a, double b, double c = 0.0) {
  JointVector v = JointVector::Zero();
  v << a, b, c, 0.1 * a, -0.2 * b, 0.3 * c;
  return v;
}

// The smallest distance from `p` to the path, sampled every millisecond.
double closest(const JointPathTrajectory& tr, const JointVector& p) {
  double best = 1e9;
  for (double t = 0; t <= tr.duration(); t += 1e-3)
    best = std::min(best, (tr.sample(t).position - p).norm());
  return best;
}

TEST(JointPathTrajectory, OneSegmentIsTheStraightLineInTheSlowestJointsTime) {
  const JointVector a = q(0, 0), b = q(1.0, -0.5, 0.3);
  const JointVector vmax = q(1, 2, 1).cwiseAbs() + limits(0.5), amax = limits(2.0);
  const JointPathTrajectory path({a, b}, vmax, amax);
  const JointTrajectory line(a, b, vmax, amax);
  EXPECT_NEAR(path.duration(), line.duration(), 0.01 * line.duration());
  for (double t = 0; t <= path.duration(); t += 0.01) {
    const JointVector p = path.sample(t).position;
    const double f = (p - a).dot(b - a) / (b - a).squaredNorm();
    ASSERT_LT((a + f * (b - a) - p).norm(), 1e-9) << t;  // on the line
  }
  EXPECT_EQ(path.sample(path.duration()).position, b);
}

TEST(JointPathTrajectory, PassesNearEveryViaPointWithoutStopping) {
  // Ten points on a curve, as a carry's straight line in the world is in joint space.
  std::vector<JointVector> pts;
  for (int k = 0; k < 10; ++k) pts.push_back(q(std::sin(0.1 * k), 1 - std::cos(0.1 * k), 0.05 * k));
  JointPathOptions o;
  o.max_deviation_rad = 0.02;
  const JointPathTrajectory path(pts, limits(1.0), limits(2.0), o);
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    EXPECT_LE(closest(path, pts[i]), o.max_deviation_rad + 2e-3) << "via-point " << i;
  EXPECT_EQ(path.sample(0).position, pts.front());
  EXPECT_EQ(path.sample(path.duration() + 1).position, pts.back());
  // Stop-and-go through the same points takes longer: each segment starts and ends at rest.
  double stops = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    stops += JointTrajectory(pts[i], pts[i + 1], limits(1.0), limits(2.0)).duration();
  EXPECT_LT(path.duration(), 0.5 * stops);
  // Moving all the way between the ends: no via-point is a stop.
  for (double t = 0.05; t < path.duration() - 0.05; t += 1e-3)
    ASSERT_GT(path.sample(t).velocity.norm(), 1e-3) << "stopped at " << t;
}

// A carry's descent: with the last segment exact, the path comes to rest at the via-point before
// the goal (it passes through it) and then runs on the straight line to the goal; blended, it
// cuts into that segment.
TEST(JointPathTrajectory, AnExactLastSegmentIsFollowedOnItsLineFromRest) {
  const JointVector a = q(0, 0), b = q(0.6, 0.0), c = q(0.6, -0.1);
  JointPathOptions exact;
  exact.exact_last_segment = true;
  const JointPathTrajectory tr({a, b, c}, limits(1.0), limits(2.0), exact);
  EXPECT_LT(closest(tr, b), 1e-3);
  double slowest_near_b = 1e9;
  JointVector v_before = JointVector::Zero();
  for (double t = 0; t <= tr.duration(); t += 1e-3) {
    const JointSample x = tr.sample(t);
    // Through the corner within the joints' acceleration (2 rad/s^2): at rest there, not turned
    // at speed (a rest a grid step off the corner turned it at 0.045 rad/s in one step).
    ASSERT_LT((x.velocity - v_before).cwiseAbs().maxCoeff(), 2.0 * 1e-3 * 1.05) << t;
    v_before = x.velocity;
    if ((x.position - b).norm() < 2e-3)
      slowest_near_b = std::min(slowest_near_b, x.velocity.norm());
    if (x.position[1] < -1e-4) {  // on the last segment: on the line from b to c
      const double f = (x.position - b).dot(c - b) / (c - b).squaredNorm();
      ASSERT_LT((b + f * (c - b) - x.position).norm(), 1e-6) << t;
    }
  }
  EXPECT_LT(slowest_near_b, 0.1);
  const JointPathTrajectory blended({a, b, c}, limits(1.0), limits(2.0));
  EXPECT_GT(closest(blended, b), 1e-3);
  EXPECT_LT(blended.duration(), tr.duration());
}

TEST(JointPathTrajectory, KeepsEveryJointWithinItsVelocityAndAccelerationLimits) {
  const std::vector<JointVector> pts{q(0, 0), q(0.3, 0.0, 0.2), q(0.3, 0.4), q(-0.2, 0.5, 0.1),
                                     q(-0.2, 0.5, 0.9)};
  const JointVector vmax = q(1, 1, 1).cwiseAbs() + limits(0.3);
  const JointVector amax = limits(3.0);
  const JointPathTrajectory path(pts, vmax, amax);
  const double dt = 1e-3;
  JointVector prev = path.sample(0).velocity;
  for (double t = dt; t <= path.duration(); t += dt) {
    const JointSample s = path.sample(t);
    for (int j = 0; j < effector::kArmDof; ++j) {
      ASSERT_LE(std::abs(s.velocity[j]), vmax[j] * 1.001) << "joint " << j << " t " << t;
      ASSERT_LE(std::abs(s.velocity[j] - prev[j]) / dt, amax[j] * 1.02)
          << "joint " << j << " t " << t;
    }
    // The velocity it reports is the position's rate of change.
    const JointVector fd = (path.sample(t + 1e-5).position - s.position) / 1e-5;
    ASSERT_LT((fd - s.velocity).norm(), 1e-2 * (1 + s.velocity.norm())) << t;
    prev = s.velocity;
  }
}

TEST(JointPathTrajectory, HeadsForEachViaPointInTurn) {
  const std::vector<JointVector> pts{q(0, 0), q(0.5, 0), q(0.5, 0), q(0.5, 0.5), q(1, 0.5)};
  const JointPathTrajectory path(pts, limits(1.0), limits(2.0));
  EXPECT_EQ(path.heading_for(0.0), 1);
  int last = 1;
  for (double t = 0; t <= path.duration() + 0.1; t += 1e-3) {
    const int k = path.heading_for(t);
    ASSERT_GE(k, last);
    ASSERT_NE(k, 2) << "the repeated point is dropped";
    last = k;
  }
  EXPECT_EQ(last, 4);
}

TEST(JointPathTrajectory, AStepShorterThanTheGridIsTimedFromRestToRest) {
  const JointPathTrajectory path({q(0, 0), q(1e-4, 0)}, limits(1.0), limits(1.0));
  EXPECT_TRUE(std::isfinite(path.duration()));
  EXPECT_NEAR(path.duration(), 2 * std::sqrt(1e-4 / 1.0), 1e-4);  // the triangle profile
}

TEST(JointPathTrajectory, OnePointIsAtRestThere) {
  const JointPathTrajectory path({q(0.2, 0.3)}, limits(1.0), limits(1.0));
  EXPECT_EQ(path.duration(), 0.0);
  EXPECT_EQ(path.sample(0.5).position, q(0.2, 0.3));
}

TEST(JointPathTrajectory, BadInputIsNamed) {
  EXPECT_THROW(JointPathTrajectory({}, limits(1), limits(1)), std::invalid_argument);
  JointVector bad = q(0, 0);
  bad[2] = std::nan("");
  try {
    JointPathTrajectory({q(0, 0), bad}, limits(1), limits(1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "joint path: point 1 is not finite");
  }
  JointVector v = limits(1);
  v[3] = 0;
  try {
    JointPathTrajectory({q(0, 0), q(1, 1)}, v, limits(1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint4"), std::string::npos);
  }
}

}  // namespace
}  // namespace bimanip::control
