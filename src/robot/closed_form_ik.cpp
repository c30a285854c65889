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
  return ik;
}

int ClosedFormIk::solve(const Eigen::Isometry3d& T_base_flange, Branches& out,
                        IkFailure* failure) const {
  using screw::Axis;
  const std::array<Axis, 6> ax{Axis{w_[0], r_[0]}, Axis{w_[1], r_[1]}, Axis{w_[2], r_[2]},
                               Axis{w_[3], r_[3]}, Axis{w_[4], r_[4]}, Axis{w_[5], r_[5]}};
  // G = exp(xi1 q1) ... exp(xi6 q6): the wrist joints leave the wrist centre where it is.
  const Eigen::Isometry3d G = T_base_flange * M_inv_;
  const Eigen::Vector3d p_wrist = G * wrist_;
  const double reach = (p_wrist - shoulder_).norm();
  double t3[2];
  const int n3 = screw::rotate_to_distance(ax[2], wrist_, shoulder_, reach, t3);
  if (n3 == 0) {
    if (failure != nullptr) {
      const auto range = screw::distance_range(ax[2], wrist_, shoulder_);
      const double by = reach > range.max ? reach - range.max : range.min - reach;
      *failure = {IkFailure::Reason::OutOfReach,
                  "out of reach: the wrist centre would be " + std::to_string(reach) +
                      " m from the shoulder, the arm reaches " + std::to_string(range.min) + ".." +
                      std::to_string(range.max) + " m (" + std::to_string(by) + " m too " +
                      (reach > range.max ? "far" : "near") + ")"};
    }
    return 0;
  }
  // A point on the last axis (fixed by joint 6) and one off it (fixes joint 6).
  const Eigen::Vector3d on_6 = wrist_ + w_[5];
  const Eigen::Vector3d off_6 = wrist_ + w_[5].unitOrthogonal();
  int count = 0;
  for (int i3 = 0; i3 < n3; ++i3) {
    const Eigen::Isometry3d E3 = screw::rotation_about(ax[2], t3[i3]);
    double t1[2], t2[2];
    const int n12 = screw::rotate_two_axes(ax[0], ax[1], E3 * wrist_, p_wrist, t1, t2);
    for (int i12 = 0; i12 < n12; ++i12) {
      const Eigen::Isometry3d E123 =
          screw::rotation_about(ax[0], t1[i12]) * screw::rotation_about(ax[1], t2[i12]) * E3;
      const Eigen::Isometry3d G456 = E123.inverse() * G;
      double t4[2], t5[2];
      const int n45 = screw::rotate_two_axes(ax[3], ax[4], on_6, G456 * on_6, t4, t5);
      for (int i45 = 0; i45 < n45; ++i45) {
        const Eigen::Isometry3d E45 =
            screw::rotation_about(ax[3], t4[i45]) * screw::rotation_about(ax[4], t5[i45]);
        const double t6 = screw::rotate_onto(ax[5], off_6, E45.inverse() * (G456 * off_6));
        out[std::size_t(count++)] << t1[i12], t2[i12], wrap(t3[i3]), t4[i45], t5[i45], t6;
      }
    }
  }
  if (count == 0 && failure != nullptr)
    *failure = {IkFailure::Reason::OutOfReach, "out of reach: no shoulder solution"};
  return count;
}

}  // namespace bimanip::robot
