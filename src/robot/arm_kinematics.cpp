#include "bimanip/robot/arm_kinematics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "robot/text.hpp"

namespace bimanip::robot {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBranchTolerance = 1e-9;  // a branch must reproduce the pose to this (m, rad)

using text::degrees;
std::string fmt(double v, int precision = 4) { return text::fixed(v, precision); }

// Position error and rotation error (angle-axis) taking `from` to `to`, both in the base frame.
Eigen::Matrix<double, 6, 1> twist_error(const Eigen::Isometry3d& from,
                                        const Eigen::Isometry3d& to) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = to.translation() - from.translation();
  const Eigen::AngleAxisd aa(to.linear() * from.linear().transpose());
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

}  // namespace

const char* to_string(IkFailure::Reason reason) {
  switch (reason) {
    case IkFailure::Reason::OutOfReach:
      return "out_of_reach";
    case IkFailure::Reason::JointLimit:
      return "joint_limit";
    case IkFailure::Reason::Singular:
      return "singular";
    case IkFailure::Reason::NoConvergence:
      return "no_convergence";
  }
  return "unknown";
}

PoseError pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return {(a.translation() - b.translation()).norm(),
          Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle()};
}

ArmKinematics::ArmKinematics(ArmModel model) : model_(std::move(model)) {
  if (model_.joints.size() != 6)
    throw std::invalid_argument("arm '" + model_.name + "': ArmKinematics needs 6 joints, got " +
                                std::to_string(model_.joints.size()));
  for (auto& j : model_.joints) {
    if (j.axis.norm() < 1e-9)
      throw std::invalid_argument("arm '" + model_.name + "': " + j.name + " has a zero axis");
    j.axis.normalize();
    if (!(j.lower_rad < j.upper_rad))
      throw std::invalid_argument("arm '" + model_.name + "': " + j.name +
                                  " has lower limit >= upper limit");
  }
  closed_form_ = ClosedFormIk::from_model(model_, &no_closed_form_);
  for (int i = 0; i < 6; ++i) {
    limits_.lower[i] = model_.joints[std::size_t(i)].lower_rad;
    limits_.upper[i] = model_.joints[std::size_t(i)].upper_rad;
  }
}

std::array<Eigen::Isometry3d, 6> ArmKinematics::T_base_joints(const JointVector& q) const {
  std::array<Eigen::Isometry3d, 6> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    const JointModel& j = model_.joints[std::size_t(i)];
    T = T * j.T_parent_joint;
    T.linear() = T.linear() * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
    frames[std::size_t(i)] = T;
  }
  return frames;
}

Eigen::Vector3d ArmKinematics::flange_point_acceleration(const JointVector& q,
                                                         const JointVector& qd,
                                                         const JointVector& qdd,
                                                         const Eigen::Vector3d& p_flange) const {
  constexpr double h = 0.01;
  const auto at = [&](double t) -> Eigen::Vector3d {
    return T_base_flange(q + t * qd + 0.5 * t * t * qdd) * p_flange;
  };
  return (at(h) - 2 * at(0) + at(-h)) / (h * h);
}

Eigen::Isometry3d ArmKinematics::T_base_flange(const JointVector& q) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    const JointModel& j = model_.joints[std::size_t(i)];
    T = T * j.T_parent_joint;
    T.linear() = T.linear() * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
  }
  return T;
}

Eigen::Isometry3d ArmKinematics::T_base_tool(const JointVector& q) const {
  return T_base_flange(q) * model_.T_flange_tool;
}

Jacobian ArmKinematics::jacobian(const JointVector& q) const {
  const auto frames = T_base_joints(q);
  const Eigen::Vector3d p_tool = (frames[5] * model_.T_flange_tool).translation();
  Jacobian J;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d z = frames[std::size_t(i)].linear() * model_.joints[std::size_t(i)].axis;
    J.col(i).head<3>() = z.cross(p_tool - frames[std::size_t(i)].translation());
    J.col(i).tail<3>() = z;
  }
  return J;
}

double ArmKinematics::manipulability(const JointVector& q) const {
  const Jacobian J = jacobian(q);
  return std::sqrt(std::max(0.0, (J * J.transpose()).determinant()));
}

std::optional<std::string> ArmKinematics::singularity(const JointVector& q,
                                                      double tolerance) const {
  const Eigen::JacobiSVD<Jacobian> svd(jacobian(q));
  const double sigma_min = svd.singularValues()(5);
  if (sigma_min >= tolerance) return std::nullopt;
  const std::string tail = " (smallest singular value of J " + fmt(sigma_min, 6) + ")";
  if (!closed_form_) return "singular" + tail;
  // Name the classic cases of the shoulder + spherical wrist family, the nearest first.
  const auto frames = T_base_joints(q);
  auto axis = [&](int i) {
    return Eigen::Vector3d(frames[std::size_t(i)].linear() * model_.joints[std::size_t(i)].axis);
  };
  const auto& J = model_.joints;
  const Eigen::Vector3d wrist = frames[3].translation();
  const Eigen::Vector3d shoulder = frames[0] * (frames[0].inverse() * frames[1]).translation();
  const Eigen::Vector3d elbow = frames[2].translation();
  const double wrist_sin = axis(3).cross(axis(5)).norm();
  const double shoulder_m = (wrist - frames[0].translation()).cross(axis(0)).norm();
  const double elbow_sin =
      (elbow - shoulder).normalized().cross((wrist - elbow).normalized()).norm();
  if (wrist_sin <= shoulder_m && wrist_sin <= elbow_sin)
    return "wrist singularity: " + J[3].name + " and " + J[5].name + " axes aligned (" +
           fmt(degrees(std::asin(std::min(1.0, wrist_sin))), 3) + " deg apart)" + tail;
  if (shoulder_m <= elbow_sin)
    return "shoulder singularity: wrist centre " + fmt(shoulder_m, 4) + " m from the " + J[0].name +
           " axis" + tail;
  return "elbow singularity: arm stretched or folded (" + J[2].name + ")" + tail;
}

bool ArmKinematics::within_limits(const JointVector& q) const {
  for (int i = 0; i < 6; ++i) {
    const JointModel& j = model_.joints[std::size_t(i)];
    if (!(q[i] >= j.lower_rad && q[i] <= j.upper_rad)) return false;
  }
  return true;
}

std::optional<std::string> ArmKinematics::limit_violation(const JointVector& q) const {
  for (int i = 0; i < 6; ++i) {
    const JointModel& j = model_.joints[std::size_t(i)];
    const auto say = [&](const char* side, double limit) {
      return j.name + " = " + fmt(q[i]) + " rad (" + fmt(degrees(q[i]), 2) + " deg) " + side +
             " limit " + fmt(limit) + " rad (" + fmt(degrees(limit), 2) + " deg)";
    };
    if (!std::isfinite(q[i])) return j.name + " is not a finite number";
    if (q[i] < j.lower_rad) return say("below its lower", j.lower_rad);
    if (q[i] > j.upper_rad) return say("above its upper", j.upper_rad);
  }
  return std::nullopt;
}

std::vector<JointVector> ArmKinematics::inverse_all(const Eigen::Isometry3d& T_base_tool,
                                                    IkFailure* failure) const {
  std::vector<JointVector> found;
  if (!closed_form_) {
    // Generic chain: the numerical solver from the middle of the joint ranges.
    JointVector mid;
    for (int i = 0; i < 6; ++i)
      mid[i] =
          0.5 * (model_.joints[std::size_t(i)].lower_rad + model_.joints[std::size_t(i)].upper_rad);
    if (auto q = inverse_numeric(T_base_tool, mid, {}, failure)) found.push_back(*q);
    return found;
  }
  const Eigen::Isometry3d T_base_flange_target = T_base_tool * model_.T_flange_tool.inverse();
  ClosedFormIk::Branches branches;
  const int n = closed_form_->solve(T_base_flange_target, branches, failure, &limits_);
  expand_branches(branches, n, T_base_tool, found, nullptr);
  if (found.empty() && failure != nullptr) {
    // Solve again without pruning, to say which limit stops the nearest branch.
    const int all = closed_form_->solve(T_base_flange_target, branches, failure);
    if (all > 0) {
      JointVector nearest;
      expand_branches(branches, all, T_base_tool, found, &nearest);
      *failure = {
          IkFailure::Reason::JointLimit,
          "no branch within the joint limits (" + std::to_string(all) +
              " branches reach the pose); the nearest: " + limit_violation(nearest).value_or("?")};
    }
  }
  return found;
}

void ArmKinematics::expand_branches(const ClosedFormIk::Branches& branches, int n,
                                    const Eigen::Isometry3d& T_base_tool,
                                    std::vector<JointVector>& found, JointVector* nearest) const {
  double best_excess = INFINITY;
  for (int b = 0; b < n; ++b) {
    // Each angle may need a turn of 2 pi to land in its range; joints with ranges wider than
    // 2 pi give more than one solution per branch.
    std::array<std::array<double, 3>, 6> options{};
    std::array<int, 6> counts{};
    double excess = 0.0;
    for (int i = 0; i < 6; ++i) {
      const JointModel& j = model_.joints[std::size_t(i)];
      double closest = INFINITY;
      for (int k = -1; k <= 1; ++k) {
        const double v = branches[std::size_t(b)][i] + k * kTwoPi;
        if (v >= j.lower_rad && v <= j.upper_rad)
          options[std::size_t(i)][std::size_t(counts[std::size_t(i)]++)] = v;
        closest = std::min(closest, std::max({j.lower_rad - v, v - j.upper_rad, 0.0}));
      }
      excess += closest;
    }
    if (std::find(counts.begin(), counts.end(), 0) != counts.end()) {
      if (nearest != nullptr && excess < best_excess) {
        best_excess = excess;
        *nearest = branches[std::size_t(b)];
        for (int i = 0; i < 6; ++i)
          if (counts[std::size_t(i)] > 0) (*nearest)[i] = options[std::size_t(i)][0];
      }
      continue;
    }
    std::array<int, 6> pick{};
    while (true) {
      JointVector q;
      for (int i = 0; i < 6; ++i) q[i] = options[std::size_t(i)][std::size_t(pick[std::size_t(i)])];
      // Keep only branches that reproduce the pose (degenerate subproblems can clamp). The
      // Frobenius distance of the rotations is sqrt(2) x their angle for small angles.
      const Eigen::Isometry3d T = this->T_base_tool(q);
      if ((T.translation() - T_base_tool.translation()).norm() < kBranchTolerance &&
          (T.linear() - T_base_tool.linear()).norm() < kBranchTolerance)
        found.push_back(q);
      int i = 0;
      while (i < 6 && ++pick[std::size_t(i)] == counts[std::size_t(i)]) pick[std::size_t(i++)] = 0;
      if (i == 6) break;
    }
  }
}

std::optional<JointVector> ArmKinematics::inverse_nearest(const Eigen::Isometry3d& T_base_tool,
                                                          const JointVector& seed,
                                                          IkFailure* failure) const {
  if (!closed_form_) return inverse_numeric(T_base_tool, seed, {}, failure);
  const auto all = inverse_all(T_base_tool, failure);
  if (all.empty()) return std::nullopt;
  return *std::min_element(all.begin(), all.end(), [&](const JointVector& a, const JointVector& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
}

std::optional<JointVector> ArmKinematics::inverse_numeric(const Eigen::Isometry3d& T_base_tool,
                                                          const JointVector& seed,
                                                          const NumericIkOptions& options,
                                                          IkFailure* failure) const {
  JointVector lower, upper;
  for (int i = 0; i < 6; ++i) {
    lower[i] = model_.joints[std::size_t(i)].lower_rad;
    upper[i] = model_.joints[std::size_t(i)].upper_rad;
  }
  const auto clamp = [&](const JointVector& q) { return q.cwiseMax(lower).cwiseMin(upper); };
  std::mt19937_64 rng(options.random_seed);
  double best_residual = INFINITY;
  JointVector best = clamp(seed);
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    JointVector q = clamp(seed);
    if (attempt > 0) {
      for (int i = 0; i < 6; ++i) {
        std::uniform_real_distribution<double> u(std::max(lower[i], -std::numbers::pi),
                                                 std::min(upper[i], std::numbers::pi));
        q[i] = u(rng);
      }
    }
    // Levenberg-Marquardt on the pose error, projecting every step onto the joint box.
    Eigen::Matrix<double, 6, 1> e = twist_error(this->T_base_tool(q), T_base_tool);
    double lambda = 1e-3;
    for (int it = 0; it < options.max_iterations; ++it) {
      if (e.head<3>().norm() < options.tolerance && e.tail<3>().norm() < options.tolerance)
        return q;
      const Jacobian J = jacobian(q);
      const Jacobian A = J.transpose() * J + lambda * Jacobian::Identity();
      const JointVector dq = A.ldlt().solve(J.transpose() * e);
      const JointVector q_next = clamp(q + dq);
      const Eigen::Matrix<double, 6, 1> e_next =
          twist_error(this->T_base_tool(q_next), T_base_tool);
      if (e_next.squaredNorm() < e.squaredNorm()) {
        q = q_next;
        e = e_next;
        lambda = std::max(lambda * 0.2, 1e-12);
      } else {
        lambda *= 10.0;
        if (lambda > 1e6) break;  // stuck against a limit or in a local minimum: restart
      }
    }
    if (e.norm() < best_residual) {
      best_residual = e.norm();
      best = q;
    }
  }
  if (failure != nullptr) {
    const auto singular = singularity(best);
    *failure = {singular ? IkFailure::Reason::Singular : IkFailure::Reason::NoConvergence,
                "no convergence after " + std::to_string(options.restarts + 1) +
                    " starts: best residual " + fmt(best_residual, 6) +
                    (singular ? "; " + *singular : std::string())};
  }
  return std::nullopt;
}

}  // namespace bimanip::robot
