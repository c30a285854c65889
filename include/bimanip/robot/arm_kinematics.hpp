#pragma once
// Kinematics of one arm of the model: forward kinematics, geometric Jacobian and inverse
// kinematics. The contract other layers (control/, task/, sim/ tests) code against; robot/
// implements it (closed form for the IRp-6 geometry, numerical for any chain).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/closed_form_ik.hpp"

namespace bimanip::robot {

using JointVector = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, 6>;  // rows: linear (x y z), then angular

// Why an inverse-kinematics request has no answer.
struct IkFailure {
  enum class Reason { OutOfReach, JointLimit, Singular, NoConvergence } reason;
  std::string message;  // names the pose, the joint and the limit that fails
};

[[nodiscard]] const char* to_string(IkFailure::Reason reason);

// Settings of the numerical solver (damped least squares with Levenberg-Marquardt damping).
struct NumericIkOptions {
  int max_iterations = 100;       // per attempt
  int restarts = 20;              // random joint vectors tried after the seed fails
  double tolerance = 1e-10;       // on |position error| (m) and |rotation error| (rad)
  std::uint64_t random_seed = 1;  // restarts are deterministic for a given seed
};

class ArmKinematics {
 public:
  // Needs six joints; throws std::invalid_argument naming what is wrong otherwise.
  explicit ArmKinematics(ArmModel model);

  [[nodiscard]] const ArmModel& model() const { return model_; }

  // Pose of the tool frame F_e (jaw centre) in the arm's base frame F_b.
  [[nodiscard]] Eigen::Isometry3d T_base_tool(const JointVector& q) const;
  [[nodiscard]] Eigen::Isometry3d T_base_flange(const JointVector& q) const;
  // The base-frame acceleration of a point fixed in the flange frame, the joints at q moving at qd
  // and accelerating at qdd: J qdd + dJ/dt qd, as the second difference of the point's position
  // along q + t qd + t^2 qdd / 2 over 10 ms either side.
  [[nodiscard]] Eigen::Vector3d flange_point_acceleration(const JointVector& q,
                                                          const JointVector& qd,
                                                          const JointVector& qdd,
                                                          const Eigen::Vector3d& p_flange) const;
  // Frame of each joint (after its rotation) in the base frame; [5] is the flange.
  [[nodiscard]] std::array<Eigen::Isometry3d, 6> T_base_joints(const JointVector& q) const;
  // Geometric Jacobian at the tool point, expressed in the base frame: [v; w] = J qdot.
  [[nodiscard]] Jacobian jacobian(const JointVector& q) const;
  // Yoshikawa's manipulability sqrt(det(J J^T)) at the tool point (0 when singular).
  [[nodiscard]] double manipulability(const JointVector& q) const;
  // Which singularity q is in or near (smallest singular value of J below `tolerance`):
  // "wrist singularity: joint4 and joint6 axes aligned (...)", or nullopt when regular.
  [[nodiscard]] std::optional<std::string> singularity(const JointVector& q,
                                                       double tolerance = 1e-3) const;

  // All joint solutions reaching T_base_tool within the limits (empty + reason if none).
  // `failure` is filled when no solution exists. Closed form when the chain allows it
  // (has_closed_form()), otherwise the numerical solver from random starts.
  [[nodiscard]] std::vector<JointVector> inverse_all(const Eigen::Isometry3d& T_base_tool,
                                                     IkFailure* failure = nullptr) const;
  // The solution nearest to `seed` (joint-space distance), if any.
  [[nodiscard]] std::optional<JointVector> inverse_nearest(const Eigen::Isometry3d& T_base_tool,
                                                           const JointVector& seed,
                                                           IkFailure* failure = nullptr) const;
  // The generic numerical solver, for any chain: from `seed`, then from seeded random restarts.
  [[nodiscard]] std::optional<JointVector> inverse_numeric(const Eigen::Isometry3d& T_base_tool,
                                                           const JointVector& seed,
                                                           const NumericIkOptions& options = {},
                                                           IkFailure* failure = nullptr) const;

  [[nodiscard]] bool within_limits(const JointVector& q) const;
  // The first joint outside its limits: "joint3 = 1.6200 rad above its upper limit 1.4835 rad".
  [[nodiscard]] std::optional<std::string> limit_violation(const JointVector& q) const;

  [[nodiscard]] bool has_closed_form() const { return closed_form_.has_value(); }
  // Why the closed form does not apply (empty when it does).
  [[nodiscard]] const std::string& closed_form_unavailable_reason() const {
    return no_closed_form_;
  }

 private:
  // Turns closed-form branches into solutions within the limits that reproduce the pose;
  // `nearest` gets the violating branch closest to the limits.
  void expand_branches(const ClosedFormIk::Branches& branches, int n,
                       const Eigen::Isometry3d& T_base_tool, std::vector<JointVector>& found,
                       JointVector* nearest) const;

  ArmModel model_;
  std::optional<ClosedFormIk> closed_form_;
  ClosedFormIk::Limits limits_;
  std::string no_closed_form_;
};

// Position error (m) and rotation angle error (rad) between two poses.
struct PoseError {
  double position_m;
  double rotation_rad;
};
[[nodiscard]] PoseError pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace bimanip::robot
