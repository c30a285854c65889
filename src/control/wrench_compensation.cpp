#include "bimanip/control/wrench_compensation.hpp"

namespace bimanip::control {

WrenchCompensator::WrenchCompensator(Payload payload, Eigen::Vector3d gravity_base)
    : payload_(std::move(payload)), gravity_base_(std::move(gravity_base)) {}

Wrench WrenchCompensator::gravity(const Eigen::Matrix3d& R_base_sensor,
                                  const Eigen::Vector3d& a_base) const {
  Wrench g;
  g.force = R_base_sensor.transpose() * (payload_.mass_kg * (gravity_base_ - a_base));
  g.torque = payload_.com_sensor.cross(g.force);
  return g;
}

Wrench WrenchCompensator::compensate(const Wrench& raw, const Eigen::Matrix3d& R_base_sensor,
                                     const Eigen::Vector3d& a_base) const {
  const Wrench g = gravity(R_base_sensor, a_base);
  Wrench out;
  out.force = raw.force - bias_.force - g.force;
  out.torque = raw.torque - bias_.torque - g.torque;
  return out;
}

void WrenchCompensator::tare(const Wrench& raw, const Eigen::Matrix3d& R_base_sensor,
                             const Eigen::Vector3d& a_base) {
  const Wrench g = gravity(R_base_sensor, a_base);
  bias_.force = raw.force - g.force;
  bias_.torque = raw.torque - g.torque;
}

Wrench transform_wrench(const Wrench& w_A, const Eigen::Isometry3d& T_A_B) {
  // Moment about B: tau_B = tau_A + (p_A - p_B) x f = tau_A - p_B x f (all in A), then rotate.
  const Eigen::Vector3d p = T_A_B.translation();
  const Eigen::Matrix3d R_BA = T_A_B.rotation().transpose();
  Wrench w_B;
  w_B.force = R_BA * w_A.force;
  w_B.torque = R_BA * (w_A.torque - p.cross(w_A.force));
  return w_B;
}

}  // namespace bimanip::control
