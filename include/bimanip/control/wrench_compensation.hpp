#pragma once
// Wrist F/T processing: removal of the sensor bias and of the payload's gravity and inertia (the
// gripper hangs below the sensor, so its weight shows in the raw reading and turns with the wrist,
// and a fast motion's m a reads like a contact), and moving a wrench from the sensor frame to the
// tool frame. The payload's rotational inertia is not modelled: its angular acceleration stays in
// the torque.
//
// Convention: the raw reading is the wrench the tool side exerts on the sensor, i.e. the sum of
// the external loads on the tool (payload weight and contacts). The wrench the robot applies to
// its environment is the opposite of the compensated reading.

#include <Eigen/Geometry>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::control {

using effector::Wrench;

struct Payload {
  double mass_kg = 0.0;
  Eigen::Vector3d com_sensor = Eigen::Vector3d::Zero();  // centre of mass in the sensor frame
};

class WrenchCompensator {
 public:
  explicit WrenchCompensator(Payload payload = {},
                             Eigen::Vector3d gravity_base = Eigen::Vector3d(0, 0, -9.81));

  // The payload's weight as the sensor sees it when its frame has orientation R_base_sensor and
  // its centre of mass accelerates at a_base (base frame): m (g - a), about the sensor's origin.
  [[nodiscard]] Wrench gravity(const Eigen::Matrix3d& R_base_sensor,
                               const Eigen::Vector3d& a_base = Eigen::Vector3d::Zero()) const;
  // raw - bias - gravity: the external contact wrench on the tool, in the sensor frame.
  [[nodiscard]] Wrench compensate(const Wrench& raw, const Eigen::Matrix3d& R_base_sensor,
                                  const Eigen::Vector3d& a_base = Eigen::Vector3d::Zero()) const;
  [[nodiscard]] const Payload& payload() const { return payload_; }
  // Takes the present reading (no contact assumed) as the bias.
  void tare(const Wrench& raw, const Eigen::Matrix3d& R_base_sensor,
            const Eigen::Vector3d& a_base = Eigen::Vector3d::Zero());
  [[nodiscard]] const Wrench& bias() const { return bias_; }

 private:
  Payload payload_;
  Eigen::Vector3d gravity_base_;
  Wrench bias_;
};

// A wrench given in frame A (moments about A's origin) expressed in frame B with moments about
// B's origin, T_A_B being B's pose in A.
Wrench transform_wrench(const Wrench& w_A, const Eigen::Isometry3d& T_A_B);

}  // namespace bimanip::control
