#include "bimanip/robot/closed_form_ik.hpp"

#include <cmath>
#include <numbers>

#include "bimanip/robot/arm_kinematics.hpp"
#include "robot/screw_subproblems.hpp"

namespace bimanip::robot {
namespace {

constexpr double kMeet = 1e-9;  // how close two axes must pass to count as meeting (m)

// Closest point on line a to line b, and the lines' distance; false when parallel.
bool closest_point(const Eigen::Vector3d& wa, const Eigen::Vector3d& ra, const Eigen::Vector3d& wb,
                   const Eigen::Vector3d& rb, Eigen::Vector3d& on_a, double& distance) {
  const Eigen::Vector3d n = wa.cross(wb);
  if (n.norm() < 1e-9) return false;
  const Eigen::Vector3d d = rb - ra;
  const double ta = d.cross(wb).dot(n) / n.squaredNorm();
  on_a = ra + ta * wa;
  distance = std::abs(d.dot(n)) / n.norm();
  return true;
}

double line_distance(const Eigen::Vector3d& w, const Eigen::Vector3d& r, const Eigen::Vector3d& p) {
  return (p - r).cross(w).norm();
}

double wrap(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

bool reject(std::string* why, const std::string& text) {
  if (why != nullptr) *why = text;
  return false;
}

}  // namespace

std::optional<ClosedFormIk> ClosedFormIk::from_model(const ArmModel& model, std::string* why) {
  if (model.joints.size() != 6) {
    reject(why, "needs 6 joints, the chain has " + std::to_string(model.joints.size()));
    return std::nullopt;
  }
  ClosedFormIk ik;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * model.joints[std::size_t(i)].T_parent_joint;
    ik.w_[i] = (T.linear() * model.joints[std::size_t(i)].axis).normalized();
    ik.r_[i] = T.translation();
  }
  ik.M_inv_ = T.inverse();
  const auto& names = model.joints;
  double d = 0.0;
  if (!closest_point(ik.w_[0], ik.r_[0], ik.w_[1], ik.r_[1], ik.shoulder_, d) || d > kMeet) {
    reject(why, names[0].name + " and " + names[1].name + " axes do not meet (no shoulder point)");
    return std::nullopt;
  }
  if (!closest_point(ik.w_[3], ik.r_[3], ik.w_[4], ik.r_[4], ik.wrist_, d) || d > kMeet ||
      line_distance(ik.w_[5], ik.r_[5], ik.wrist_) > kMeet) {
    reject(why, names[3].name + ", " + names[4].name + " and " + names[5].name +
                    " axes do not meet in one point (not a spherical wrist)");
    return std::nullopt;
  }
  if (ik.w_[4].cross(ik.w_[5]).norm() < 1e-9) {
    reject(why, names[4].name + " and " + names[5].name + " axes are parallel");
    return std::nullopt;
  }
  if (line_distance(ik.w_[2], ik.r_[2], ik.wrist_) < 1e-6 ||
      line_distance(ik.w_[2], ik.r_[2], ik.shoulder_) < 1e-6) {
    reject(why, names[2].name + " axis passes through the shoulder or the wrist centre");
    return std::nullopt;
  }
  ik.r_[0] = ik.r_[1] = ik.shoulder_;
  ik.r_[3] = ik.r_[4] = ik.r_[5] = ik.wrist_;
  for (std::size_t i = 0; i < 6; ++i) {
    const Eigen::Vector3d& w = ik.w_[i];
    ik.K_[i] << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    ik.K2_[i] = ik.K_[i] * ik.K_[i];
  }
  return ik;
}

Eigen::Matrix3d ClosedFormIk::rot(int i, double theta) const {
  // Rodrigues with the axis' skew matrix K precomputed: I + sin K + (1 - cos) K^2.
  return Eigen::Matrix3d::Identity() + std::sin(theta) * K_[std::size_t(i)] +
         (1.0 - std::cos(theta)) * K2_[std::size_t(i)];
}

int ClosedFormIk::solve(const Eigen::Isometry3d& T_base_flange, Branches& out, IkFailure* failure,
                        const Limits* limits) const {
  const auto fits = [limits](int i, double angle) {
    if (limits == nullptr) return true;
    for (int k = -1; k <= 1; ++k) {
      const double v = angle + k * 2.0 * std::numbers::pi;
      if (v >= limits->lower[i] && v <= limits->upper[i]) return true;
    }
    return false;
  };
  using screw::Axis;
  const Axis a1{w_[0], r_[0]}, a2{w_[1], r_[1]}, a3{w_[2], r_[2]};
  // The wrist joints rotate about axes through the wrist centre: solved on directions alone.
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const Axis a4{w_[3], origin}, a5{w_[4], origin}, a6{w_[5], origin};
  // G = exp(xi1 q1) ... exp(xi6 q6): the wrist joints leave the wrist centre where it is.
  const Eigen::Isometry3d G = T_base_flange * M_inv_;
  const Eigen::Vector3d p_wrist = G * wrist_;
  const double reach = (p_wrist - shoulder_).norm();
  double t3[2];
  const int n3 = screw::rotate_to_distance(a3, wrist_, shoulder_, reach, t3);
  if (n3 == 0) {
    if (failure != nullptr) {
      const auto range = screw::distance_range(a3, wrist_, shoulder_);
      const double by = reach > range.max ? reach - range.max : range.min - reach;
      *failure = {IkFailure::Reason::OutOfReach,
                  "out of reach: the wrist centre would be " + std::to_string(reach) +
                      " m from the shoulder, the arm reaches " + std::to_string(range.min) + ".." +
                      std::to_string(range.max) + " m (" + std::to_string(by) + " m too " +
                      (reach > range.max ? "far" : "near") + ")"};
    }
    return 0;
  }
  // A direction along the last axis (fixed by joint 6) and one across it (fixes joint 6).
  const Eigen::Vector3d& along_6 = w_[5];
  const Eigen::Vector3d across_6 = w_[5].unitOrthogonal();
  int count = 0;
  for (int i3 = 0; i3 < n3; ++i3) {
    if (!fits(2, t3[i3])) continue;
    const Eigen::Matrix3d R3 = rot(2, t3[i3]);
    const Eigen::Vector3d elbow_wrist = R3 * (wrist_ - r_[2]) + r_[2];
    double t1[2], t2[2];
    const int n12 = screw::rotate_two_axes(a1, a2, elbow_wrist, p_wrist, t1, t2);
    for (int i12 = 0; i12 < n12; ++i12) {
      if (!fits(0, t1[i12]) || !fits(1, t2[i12])) continue;
      const Eigen::Matrix3d R123 = rot(0, t1[i12]) * rot(1, t2[i12]) * R3;
      const Eigen::Matrix3d R456 = R123.transpose() * G.linear();
      double t4[2], t5[2];
      const int n45 = screw::rotate_two_axes(a4, a5, along_6, R456 * along_6, t4, t5);
      for (int i45 = 0; i45 < n45; ++i45) {
        const Eigen::Matrix3d R45 = rot(3, t4[i45]) * rot(4, t5[i45]);
        const double t6 = screw::rotate_onto(a6, across_6, R45.transpose() * (R456 * across_6));
        out[std::size_t(count++)] << t1[i12], t2[i12], wrap(t3[i3]), t4[i45], t5[i45], t6;
      }
    }
  }
  if (count == 0 && limits == nullptr && failure != nullptr)
    *failure = {IkFailure::Reason::OutOfReach, "out of reach: no shoulder solution"};
  return count;
}

}  // namespace bimanip::robot
