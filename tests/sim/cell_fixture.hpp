#pragma once
// An IRp-6-like cell model built in code for the sim tests (a URDF-style chain with the
// reference link lengths), and an FK computed directly from the JointModel chain, so the
// tests check MuJoCo's kinematics against the model independently of robot/.

#include <Eigen/Geometry>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::sim::test {

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

inline robot::ArmModel irp6_like_arm(const std::string& name) {
  robot::ArmModel arm;
  arm.name = name;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  struct J {
    Eigen::Isometry3d T;
    Eigen::Vector3d axis;
    double lo, hi, effort, mass;
  };
  const J joints[6] = {{translation(0, 0, 0.2), Z, -2.96, 2.96, 1500, 30},
                       {translation(0, 0, 0.75), Y, -1.6, 1.6, 1500, 20},
                       {translation(0, 0, 0.455), Y, -2.6, 2.6, 800, 12},
                       {translation(0.67, 0, 0), X, -3.1, 3.1, 150, 3},
                       {translation(0, 0, 0), Y, -2.0, 2.0, 150, 2},
                       {translation(0.19, 0, 0), X, -2.88, 2.93, 80, 1}};
  for (int j = 0; j < 6; ++j) {
    robot::JointModel jm;
    jm.name = "joint" + std::to_string(j + 1);
    jm.T_parent_joint = joints[j].T;
    jm.axis = joints[j].axis;
    jm.lower_rad = joints[j].lo;
    jm.upper_rad = joints[j].hi;
    jm.max_effort_nm = joints[j].effort;
    arm.joints.push_back(jm);
    robot::LinkInertia li;
    li.mass_kg = joints[j].mass;
    li.com = j == 2 ? Eigen::Vector3d(0.3, 0, 0)
                    : (j == 1 ? Eigen::Vector3d(0, 0, 0.2) : Eigen::Vector3d::Zero());
    li.diagonal_inertia = Eigen::Vector3d::Constant(0.05 * joints[j].mass);
    arm.links.push_back(li);
  }
  // Tool z (approach) along the flange's x, tool y (jaw closing) along the flange's y.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Y).toRotationMatrix();
  arm.T_flange_sensor = translation(0.02, 0, 0);
  arm.T_flange_sensor.linear() = R;
  arm.T_flange_tool = translation(0.25, 0, 0);
  arm.T_flange_tool.linear() = R;
  arm.T_flange_camera = translation(0.05, 0, 0.09);
  arm.T_flange_camera.linear() = R;
  return arm;
}

inline robot::CellModel irp6_like_cell() {
  robot::CellModel cell;
  cell.arms = {irp6_like_arm("arm1"), irp6_like_arm("arm2")};
  cell.T_world_base[0] = translation(-0.95, 0, 0);
  cell.T_world_base[1] = translation(0.95, 0, 0);
  cell.T_world_base[1].linear() =
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cell.T_world_cube_home = translation(0, 0, 1.0);
  return cell;
}

using Joints = Eigen::Matrix<double, 6, 1>;

// T_base_tool straight from the chain: prod_j T_parent_joint * Rot(axis_j, q_j), then the tool.
inline Eigen::Isometry3d chain_fk(const robot::ArmModel& arm, const Joints& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int j = 0; j < 6; ++j) {
    T = T * arm.joints[j].T_parent_joint * Eigen::AngleAxisd(q[j], arm.joints[j].axis.normalized());
  }
  return T * arm.T_flange_tool;
}

// A configuration with the tool horizontal, pointing along the base's +x.
inline Joints horizontal_tool_pose() {
  Joints q;
  q << 0.0, 0.3, 0.4, 0.0, -0.7, 0.0;
  return q;
}

}  // namespace bimanip::sim::test
