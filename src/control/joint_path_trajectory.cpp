#include "bimanip/control/joint_path_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bimanip::control {
namespace {
constexpr double kSame = 1e-9;  // points closer than this (rad) are one
}  // namespace

JointPathTrajectory::JointPathTrajectory(const std::vector<JointVector>& points,
                                         const JointVector& max_velocity,
                                         const JointVector& max_acceleration,
                                         JointPathOptions options) {
  if (points.empty()) throw std::invalid_argument("joint path: no points");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("joint path: point " + std::to_string(i) + " is not finite");
  for (int j = 0; j < effector::kArmDof; ++j)
    if (!(max_velocity[j] > 0.0) || !(max_acceleration[j] > 0.0))
      throw std::invalid_argument("joint path: joint" + std::to_string(j + 1) +
                                  " needs positive velocity and acceleration limits");
  if (!(options.max_deviation_rad >= 0.0) || !(options.step_rad > 0.0))
    throw std::invalid_argument("joint path: max_deviation_rad >= 0 and step_rad > 0 needed");
  std::vector<JointVector> p{points.front()};
  point_index_ = {0};
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - p.back()).norm() > kSame) {
      p.push_back(points[i]);
      point_index_.push_back(static_cast<int>(i));
    }
  goal_ = points.back();
  add_pieces(p, options.max_deviation_rad, options.exact_last_segment);
  time_path(max_velocity, max_acceleration, options.step_rad);
}

// Lines between the points, each corner cut by the arc tangent to both lines `l` from it: the arc
// of radius l / tan(a/2) for a turn by a passes l (1 - cos(a/2)) / sin(a/2) from the corner.
void JointPathTrajectory::add_pieces(const std::vector<JointVector>& p, double max_deviation,
                                     bool exact_last) {
  const std::size_t n = p.size();
  passed_s_.assign(n, 0.0);
  if (n == 1) return;
  std::vector<JointVector> u(n - 1);
  std::vector<double> len(n - 1), cut(n, 0.0), turn(n, 0.0);
  std::vector<bool> corner(n, false);  // a change of direction without an arc: a stop
  for (std::size_t i = 0; i + 1 < n; ++i) {
    len[i] = (p[i + 1] - p[i]).norm();
    u[i] = (p[i + 1] - p[i]) / len[i];
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double a = std::acos(std::clamp(u[i - 1].dot(u[i]), -1.0, 1.0));
    if (a < 1e-6) continue;  // straight on
    // Straight back, or into an exact last segment: the arm stops at the via-point.
    corner[i] = a > M_PI - 1e-6 || (exact_last && i + 2 == n);
    if (corner[i]) continue;
    turn[i] = a;
    cut[i] = std::min(
        {len[i - 1] / 2, len[i] / 2, max_deviation * std::sin(a / 2) / (1 - std::cos(a / 2))});
  }
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Piece line;
    line.s0 = s;
    line.start = p[i] + cut[i] * u[i];
    line.direction = u[i];
    line.length = len[i] - cut[i] - cut[i + 1];
    pieces_.push_back(line);
    s += line.length;
    if (cut[i + 1] <= 0.0) {
      passed_s_[i + 1] = s;
      if (corner[i + 1]) rest_s_.push_back(s);
      continue;
    }
    Piece arc;
    arc.s0 = s;
    arc.radius = cut[i + 1] / std::tan(turn[i + 1] / 2);
    // Towards the centre: the part of the new direction across the old one.
    const JointVector inward = (u[i + 1] - u[i].dot(u[i + 1]) * u[i]).normalized();
    arc.centre = p[i + 1] - cut[i + 1] * u[i] + arc.radius * inward;
    arc.direction = -inward;
    arc.tangent = u[i];
    arc.length = arc.radius * turn[i + 1];
    pieces_.push_back(arc);
    passed_s_[i + 1] = s + arc.length / 2;
    s += arc.length;
  }
}

const JointPathTrajectory::Piece& JointPathTrajectory::piece_at(double s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double x, const Piece& q) { return x < q.s0; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

// Position, velocity and acceleration at path length s (on piece q), speed v and path
// acceleration a.
JointSample JointPathTrajectory::at_piece(const Piece& q, double s, double v, double a) {
  JointSample out;
  const double x = std::clamp(s - q.s0, 0.0, q.length);
  if (q.radius <= 0.0) {
    out.position = q.start + x * q.direction;
    out.velocity = v * q.direction;
    out.acceleration = a * q.direction;
    return out;
  }
  const double th = x / q.radius;
  const JointVector radial = std::cos(th) * q.direction + std::sin(th) * q.tangent;
  const JointVector along = -std::sin(th) * q.direction + std::cos(th) * q.tangent;
  out.position = q.centre + q.radius * radial;
  out.velocity = v * along;
  out.acceleration = a * along - (v * v / q.radius) * radial;
  return out;
}

JointSample JointPathTrajectory::at(double s, double v, double a) const {
  if (pieces_.empty()) {
    JointSample out;
    out.position = goal_;
    return out;
  }
  return at_piece(piece_at(s), s, v, a);
}

// The speed and path-acceleration bounds over [s0, s1]: the least of every piece it overlaps,
// each taken at both ends of its part of the interval (a blend can be shorter than a step).
JointPathTrajectory::Bounds JointPathTrajectory::bounds(double s0, double s1,
                                                        const JointVector& vmax,
                                                        const JointVector& amax) const {
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const auto first = &piece_at(s0) - pieces_.data(), last = &piece_at(s1) - pieces_.data();
  for (auto k = first; k <= last; ++k) {
    const Piece& q = pieces_[static_cast<std::size_t>(k)];
    const double share = q.radius > 0.0 ? 0.5 : 1.0;
    for (double s : {std::max(s0, q.s0), std::min(s1, q.s0 + q.length)}) {
      const JointSample d = at_piece(q, s, 1.0, 0.0);  // the unit tangent; the curvature vector
      for (int j = 0; j < effector::kArmDof; ++j) {
        const double dj = std::abs(d.velocity[j]), kj = std::abs(d.acceleration[j]);
        if (dj > 0) b.speed = std::min(b.speed, vmax[j] / dj);
        if (dj > 0) b.accel = std::min(b.accel, share * amax[j] / dj);
        if (kj > 0) b.speed = std::min(b.speed, std::sqrt(0.5 * amax[j] / kj));
      }
    }
  }
  return b;
}

// The fastest speed along the path at every grid point under the joints' limits, rising and
// falling at most as fast as their accelerations allow (forward, then backward pass).
void JointPathTrajectory::time_path(const JointVector& vmax, const JointVector& amax, double step) {
  const double total = pieces_.empty() ? 0.0 : pieces_.back().s0 + pieces_.back().length;
  if (total <= 0.0) {
    s_ = {0.0};
    v_ = {0.0};
    t_ = {0.0};
    return;
  }
  // The grid: each stretch between rests (the ends, the corners without an arc) on its own, with
  // a point exactly at each rest. At least two steps a stretch: the speed between them is what
  // its first and last steps, from and to rest, are timed by.
  std::vector<double> rests{0.0};
  for (const double r : rest_s_)
    if (r > rests.back() && r < total) rests.push_back(r);
  rests.push_back(total);
  s_ = {0.0};
  std::vector<bool> at_rest{true};
  for (std::size_t k = 0; k + 1 < rests.size(); ++k) {
    const double len = rests[k + 1] - rests[k];
    const auto m = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(len / step)));
    for (std::size_t i = 1; i <= m; ++i) {
      s_.push_back(i == m ? rests[k + 1] : rests[k] + len * static_cast<double>(i) / m);
      at_rest.push_back(i == m);
    }
  }
  const std::size_t n = s_.size() - 1;
  v_.assign(n + 1, 0.0);
  t_.assign(n + 1, 0.0);
  std::vector<double> accel(n), h(n);  // over step i: from s_[i] to s_[i + 1]
  std::vector<double> limit(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = s_[i + 1] - s_[i];
    const Bounds b = bounds(s_[i], s_[i + 1], vmax, amax);
    accel[i] = b.accel;
    limit[i + 1] = at_rest[i + 1] ? 0.0 : b.speed;
    if (i > 0 && !at_rest[i]) limit[i] = std::min(limit[i], b.speed);
  }
  for (std::size_t i = 1; i < n; ++i)
    v_[i] = std::min(limit[i], std::sqrt(v_[i - 1] * v_[i - 1] + 2 * accel[i - 1] * h[i - 1]));
  for (std::size_t i = n - 1; i > 0; --i)
    v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + 2 * accel[i] * h[i]));
  for (std::size_t i = 1; i <= n; ++i) t_[i] = t_[i - 1] + 2 * h[i - 1] / (v_[i - 1] + v_[i]);
}

// Where along the path, how fast, at time t (constant path acceleration over each grid step).
JointPathTrajectory::Progress JointPathTrajectory::progress(double t) const {
  if (t <= 0.0 || t_.size() < 2) return {0.0, 0.0, 0.0};
  if (t >= duration()) return {s_.back(), 0.0, 0.0};
  const auto k =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = s_[k + 1] - s_[k];
  const double a = (v_[k + 1] * v_[k + 1] - v_[k] * v_[k]) / (2 * h);
  const double dt = t - t_[k];
  return {s_[k] + v_[k] * dt + 0.5 * a * dt * dt, v_[k] + a * dt, a};
}

JointSample JointPathTrajectory::sample(double t) const {
  if (t_.size() < 2 || t >= duration()) {
    JointSample out;
    out.position = goal_;
    return out;
  }
  const Progress p = progress(t);
  return at(p.s, p.v, p.a);
}

int JointPathTrajectory::heading_for(double t) const {
  if (point_index_.size() < 2) return point_index_.empty() ? 0 : point_index_.back();
  if (t >= duration()) return point_index_.back();
  const double s = progress(t).s;
  std::size_t k = 1;
  while (k + 1 < passed_s_.size() && s >= passed_s_[k]) ++k;
  return point_index_[k];
}

JointPathTrajectory joint_path_from(const JointVector& start, const std::vector<JointVector>& via,
                                    const JointLimits& limits, JointPathOptions options) {
  std::vector<JointVector> points{start};
  points.insert(points.end(), via.begin(), via.end());
  return {points, limits.velocity, limits.acceleration, options};
}

}  // namespace bimanip::control
