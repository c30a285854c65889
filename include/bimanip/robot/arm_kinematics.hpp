#pragma once
// Kinematics of one arm of the model: forward kinematics, geometric Jacobian and inverse
// kinematics. The contract other layers (control/, task/, sim/ tests) code against; robot/
// implements it (closed form for the IRp-6 geometry, numerical for any chain).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::robot {

using JointVector = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, 6>;  // rows: linear (x y z), then angular

// Why an inverse-kinematics request has no answer.
struct IkFailure {
  enum class Reason { OutOfReach, JointLimit, Singular, NoConvergence } reason;
  std::string message;  // names the pose, the joint and the limit that fails
};

class ArmKinematics {
 public:
  explicit ArmKinematics(ArmModel model);

  [[nodiscard]] const ArmModel& model() const { return model_; }

  // Pose of the tool frame F_e (jaw centre) in the arm's base frame F_b.
  [[nodiscard]] Eigen::Isometry3d T_base_tool(const JointVector& q) const;
  [[nodiscard]] Eigen::Isometry3d T_base_flange(const JointVector& q) const;
  // Geometric Jacobian at the tool point, expressed in the base frame: [v; w] = J qdot.
  [[nodiscard]] Jacobian jacobian(const JointVector& q) const;

  // All joint solutions reaching T_base_tool within the limits (empty + reason if none).
  // `failure` is filled when no solution exists.
  [[nodiscard]] std::vector<JointVector> inverse_all(const Eigen::Isometry3d& T_base_tool,
                                                     IkFailure* failure = nullptr) const;
  // The solution nearest to `seed` (joint-space distance), if any.
  [[nodiscard]] std::optional<JointVector> inverse_nearest(const Eigen::Isometry3d& T_base_tool,
                                                           const JointVector& seed,
                                                           IkFailure* failure = nullptr) const;

  [[nodiscard]] bool within_limits(const JointVector& q) const;

 private:
  ArmModel model_;
};

}  // namespace bimanip::robot
