#pragma once
// A small, honest stand-in for the arm kinematics in planner tests: each arm is a yaw-pitch
// shoulder, an elbow with two 0.7 m links and a three-axis wrist (azimuth, elevation, roll) with
// limits, including a second "wrist flip" solution where the limits allow it. Forward and inverse
// kinematics are exact inverses of each other, so feasibility re-checks by FK mean something.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/task/grasp_oracle.hpp"

namespace bimanip::test {

using task::Arm;
using task::JointVector;

struct ToyArm {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  double shoulder_height = 0.0;
  double link = 0.7;
  double min_reach = 0.3;
  double q4_limit = 2.9;  // wrist azimuth
  double q5_limit = 2.0;  // wrist elevation
  double q6_limit = 165.0 * M_PI / 180.0;
  double cone = -0.1;  // approach direction . (base -> tool) must exceed this
};

class ToyArmOracle : public task::GraspOracle {
 public:
  explicit ToyArmOracle(std::array<ToyArm, 2> arms) : arms_(arms) {}

  // Two arms facing each other along world x, `gap` apart, shoulders at the cube's height.
  static ToyArmOracle facing(double gap = 2.1, double q6_limit_deg = 165.0, double cone = -0.1) {
    std::array<ToyArm, 2> arms;
    for (int i = 0; i < 2; ++i) {
      arms[i].T_world_base.translation() = Eigen::Vector3d((i == 0 ? -1 : 1) * gap / 2, 0, 0);
      arms[i].q6_limit = q6_limit_deg * M_PI / 180.0;
      arms[i].cone = cone;
    }
    return ToyArmOracle(arms);
  }

  std::vector<JointVector> solutions(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                     std::string* why) const override {
    const ToyArm& a = arms_[static_cast<std::size_t>(index(arm))];
    const Eigen::Isometry3d T = a.T_world_base.inverse() * T_world_tool;
    const Eigen::Vector3d p = T.translation() - Eigen::Vector3d(0, 0, a.shoulder_height);
    const double d = p.norm();
    std::vector<JointVector> out;
    if (d < a.min_reach || d > 2 * a.link - 1e-6) {
      if (why) *why = "out of reach (" + std::to_string(d) + " m)";
      return out;
    }
    const Eigen::Vector3d z = T.linear().col(2);
    if (z.dot(p / d) < a.cone) {
      if (why) *why = "approach from behind the cube";
      return out;
    }
    JointVector q;
    q[0] = std::atan2(p.y(), p.x());
    q[1] = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    q[2] = M_PI - std::acos((2 * a.link * a.link - d * d) / (2 * a.link * a.link));
    // Wrist in the yawed frame.
    const Eigen::Matrix3d R_yaw =
        Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d zl = R_yaw.transpose() * z;
    const Eigen::Vector3d yl = R_yaw.transpose() * T.linear().col(1);
    const double q5 = std::asin(std::clamp(zl.z(), -1.0, 1.0));
    const double q4 = std::hypot(zl.x(), zl.y()) < 1e-9 ? 0.0 : std::atan2(zl.y(), zl.x());
    for (int flip = 0; flip < 2; ++flip) {
      JointVector s = q;
      s[3] = wrap(q4 + flip * M_PI);
      s[4] = flip ? M_PI - q5 : q5;
      if (s[4] > M_PI) s[4] -= 2 * M_PI;
      const auto [rx, ry] = roll_frame(s[3], s[4]);
      s[5] = std::atan2(yl.dot(ry), yl.dot(rx));
      if (within_limits(arm, s) && (forward(arm, s).matrix() - T_world_tool.matrix()).norm() < 1e-6)
        out.push_back(s);
    }
    if (out.empty() && why) *why = "wrist joint limit";
    return out;
  }

  std::optional<JointVector> nearest(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                     const JointVector& seed) const override {
    std::optional<JointVector> best;
    for (const auto& q : solutions(arm, T_world_tool, nullptr))
      if (!best || (q - seed).norm() < (*best - seed).norm()) best = q;
    return best;
  }

  Eigen::Isometry3d forward(Arm arm, const JointVector& q) const override {
    const ToyArm& a = arms_[static_cast<std::size_t>(index(arm))];
    const double d = std::sqrt(2 * a.link * a.link - 2 * a.link * a.link * std::cos(M_PI - q[2]));
    const Eigen::Vector3d p(d * std::cos(q[1]) * std::cos(q[0]),
                            d * std::cos(q[1]) * std::sin(q[0]),
                            d * std::sin(q[1]) + a.shoulder_height);
    const Eigen::Matrix3d R_yaw =
        Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d zl(std::cos(q[4]) * std::cos(q[3]), std::cos(q[4]) * std::sin(q[3]),
                             std::sin(q[4]));
    const auto [rx, ry] = roll_frame(q[3], q[4]);
    const Eigen::Vector3d yl = std::cos(q[5]) * rx + std::sin(q[5]) * ry;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(1) = R_yaw * yl;
    T.linear().col(2) = R_yaw * zl;
    T.linear().col(0) = T.linear().col(1).cross(T.linear().col(2));
    T.translation() = p;
    return a.T_world_base * T;
  }

  bool within_limits(Arm arm, const JointVector& q) const override {
    const ToyArm& a = arms_[static_cast<std::size_t>(index(arm))];
    return std::abs(q[3]) <= a.q4_limit && std::abs(q[4]) <= a.q5_limit &&
           std::abs(q[5]) <= a.q6_limit;
  }

 private:
  static double wrap(double x) { return std::atan2(std::sin(x), std::cos(x)); }
  // Roll reference axes perpendicular to the approach (derivative of z w.r.t. elevation, and z x
  // it).
  static std::pair<Eigen::Vector3d, Eigen::Vector3d> roll_frame(double q4, double q5) {
    const Eigen::Vector3d z(std::cos(q5) * std::cos(q4), std::cos(q5) * std::sin(q4), std::sin(q5));
    const Eigen::Vector3d rx(-std::sin(q5) * std::cos(q4), -std::sin(q5) * std::sin(q4),
                             std::cos(q5));
    return {rx, z.cross(rx)};
  }
  std::array<ToyArm, 2> arms_;
};

// Six joints with moderate limits, for the motion-time model in tests.
inline std::array<robot::ArmModel, 2> toy_arm_models() {
  std::array<robot::ArmModel, 2> arms;
  for (auto& a : arms) {
    for (int i = 0; i < 6; ++i) {
      robot::JointModel j;
      j.name = "joint" + std::to_string(i + 1);
      j.max_velocity_radps = i < 3 ? 1.0 : 2.0;
      j.max_acceleration_radps2 = i < 3 ? 2.0 : 4.0;
      a.joints.push_back(j);
    }
  }
  return arms;
}

}  // namespace bimanip::test
