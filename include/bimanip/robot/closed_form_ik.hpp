#pragma once
// Closed-form inverse kinematics for 6R arms whose first two axes meet (shoulder) and whose last
// three meet (spherical wrist) — the IRp-6 geometry of config/cell.yaml and many industrial arms.
// Solved with Paden-Kahan subproblems on the product-of-exponentials form of the URDF chain,
// so it needs no DH parameters: it works on any chain of that family, whatever its frames.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::robot {

using JointVector = Eigen::Matrix<double, 6, 1>;
struct IkFailure;

class ClosedFormIk {
 public:
  static constexpr int kMaxBranches = 8;  // shoulder x elbow x wrist flips
  using Branches = std::array<JointVector, kMaxBranches>;

  // The solver for `model`, or nullopt with `why` (which axes do not meet) when the chain is not
  // of this family.
  static std::optional<ClosedFormIk> from_model(const ArmModel& model, std::string* why = nullptr);

  // Every branch reaching T_base_flange, angles in (-pi, pi], limits not yet applied. Returns
  // the count (0 fills `failure`: out of reach, with by how much).
  int solve(const Eigen::Isometry3d& T_base_flange, Branches& out, IkFailure* failure) const;

  // Zero-pose geometry, in the base frame.
  [[nodiscard]] const Eigen::Vector3d& shoulder() const { return shoulder_; }
  [[nodiscard]] const Eigen::Vector3d& wrist_centre() const { return wrist_; }
  [[nodiscard]] const Eigen::Vector3d& axis_direction(int i) const { return w_[i]; }
  [[nodiscard]] const Eigen::Vector3d& axis_point(int i) const { return r_[i]; }

 private:
  ClosedFormIk() = default;
  std::array<Eigen::Vector3d, 6> w_;  // joint axis directions at q = 0
  std::array<Eigen::Vector3d, 6> r_;  // a point on each axis at q = 0
  Eigen::Vector3d shoulder_;          // where axes 1 and 2 meet
  Eigen::Vector3d wrist_;             // where axes 4, 5 and 6 meet
  Eigen::Isometry3d M_inv_;           // inverse of T_base_flange(0)
};

}  // namespace bimanip::robot
