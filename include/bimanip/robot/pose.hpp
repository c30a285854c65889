#pragma once
// Poses as the field writes them: "x y z roll pitch yaw" (metres, radians, URDF fixed-axis rpy).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bimanip::robot {

// Rz(yaw) Ry(pitch) Rx(roll), translated by xyz.
[[nodiscard]] Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz,
                                                  const Eigen::Vector3d& rpy);
[[nodiscard]] Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R);

}  // namespace bimanip::robot
