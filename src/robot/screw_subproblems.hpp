#pragma once
// Paden-Kahan subproblems: the geometric building blocks of the closed-form inverse kinematics.
// Every axis is a line through `r` with unit direction `w`; rotations follow the right hand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace bimanip::robot::screw {

struct Axis {
  Eigen::Vector3d w;  // unit direction
  Eigen::Vector3d r;  // a point on the line
};

// Rotation by `theta` about the axis line, as a rigid transform.
inline Eigen::Isometry3d rotation_about(const Axis& a, double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(theta, a.w).toRotationMatrix();
  T.translation() = a.r - T.linear() * a.r;
  return T;
}

// Subproblem 1: the angle that rotates p onto q about the axis (q's projection when it cannot).
inline double rotate_onto(const Axis& a, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - a.r;
  const Eigen::Vector3d v = q - a.r;
  const Eigen::Vector3d up = u - a.w * a.w.dot(u);
  const Eigen::Vector3d vp = v - a.w * a.w.dot(v);
  return std::atan2(a.w.dot(up.cross(vp)), up.dot(vp));
}

// Subproblem 2: angles (t1, t2) with rot(a1, t1) rot(a2, t2) p = q for two axes meeting at
// a1.r. Writes up to two solutions; returns how many (0 when |p - r| != |q - r| or unreachable).
inline int rotate_two_axes(const Axis& a1, const Axis& a2, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& q, double t1[2], double t2[2]) {
  const Eigen::Vector3d u = p - a1.r;
  const Eigen::Vector3d v = q - a1.r;
  const double c12 = a1.w.dot(a2.w);
  const double den = c12 * c12 - 1.0;
  const double alpha = (c12 * a2.w.dot(u) - a1.w.dot(v)) / den;
  const double beta = (c12 * a1.w.dot(v) - a2.w.dot(u)) / den;
  const Eigen::Vector3d n = a1.w.cross(a2.w);
  double g2 =
      (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c12) / n.squaredNorm();
  // Rounding can push a tangent case just below zero; beyond that there is no solution.
  if (g2 < -1e-9 * (1.0 + u.squaredNorm())) return 0;
  g2 = std::max(g2, 0.0);
  const double g = std::sqrt(g2);
  const int count = g > 1e-12 ? 2 : 1;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d c = a1.r + alpha * a1.w + beta * a2.w + (k == 0 ? g : -g) * n;
    t2[k] = rotate_onto(a2, p, c);
    t1[k] = rotate_onto(a1, c, q);
  }
  return count;
}

// Range of |rot(a, t) p - q| over t: what subproblem 3 can reach.
struct DistanceRange {
  double min;
  double max;
};
inline DistanceRange distance_range(const Axis& a, const Eigen::Vector3d& p,
                                    const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - a.r;
  const Eigen::Vector3d v = q - a.r;
  const double h = a.w.dot(p - q);
  const double nu = (u - a.w * a.w.dot(u)).norm();
  const double nv = (v - a.w * a.w.dot(v)).norm();
  return {std::hypot(h, nu - nv), std::hypot(h, nu + nv)};
}

// Subproblem 3: angles t with |rot(a, t) p - q| = delta. Returns how many (0, 1 or 2).
inline int rotate_to_distance(const Axis& a, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                              double delta, double t[2]) {
  const Eigen::Vector3d u = p - a.r;
  const Eigen::Vector3d v = q - a.r;
  const Eigen::Vector3d up = u - a.w * a.w.dot(u);
  const Eigen::Vector3d vp = v - a.w * a.w.dot(v);
  const double h = a.w.dot(p - q);
  const double dp2 = delta * delta - h * h;
  const double nu = up.norm();
  const double nv = vp.norm();
  if (nu < 1e-12 || nv < 1e-12) return 0;  // degenerate: the distance does not depend on t
  const double theta0 = std::atan2(a.w.dot(up.cross(vp)), up.dot(vp));
  double c = (nu * nu + nv * nv - dp2) / (2.0 * nu * nv);
  if (c > 1.0 + 1e-10 || c < -1.0 - 1e-10) return 0;
  c = std::clamp(c, -1.0, 1.0);
  const double phi = std::acos(c);
  t[0] = theta0 - phi;
  t[1] = theta0 + phi;
  return phi > 1e-12 ? 2 : 1;
}

}  // namespace bimanip::robot::screw
