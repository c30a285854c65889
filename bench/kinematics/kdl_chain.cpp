#include "kdl_chain.hpp"

namespace bimanip::bench {

KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  const Eigen::Vector3d& p = T.translation();
  return {KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                        R(2, 2)),
          KDL::Vector(p.x(), p.y(), p.z())};
}

KDL::JntArray to_kdl(const Eigen::Matrix<double, 6, 1>& q) {
  KDL::JntArray a(6);
  for (int i = 0; i < 6; ++i) a(unsigned(i)) = q[i];
  return a;
}

Eigen::Matrix<double, 6, 1> from_kdl(const KDL::JntArray& a) {
  Eigen::Matrix<double, 6, 1> q;
  for (int i = 0; i < 6; ++i) q[i] = a(unsigned(i));
  return q;
}

KDL::Chain kdl_chain(const robot::ArmModel& arm) {
  // Ours: T_parent_joint(i) then the rotation of joint i. KDL's segment: its joint, then f_tip.
  // So a fixed segment carries the first origin and each joint's f_tip is the next origin.
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base_to_" + arm.joints.front().name, KDL::Joint(KDL::Joint::None),
                                to_kdl(arm.joints.front().T_parent_joint)));
  for (std::size_t i = 0; i < arm.joints.size(); ++i) {
    const robot::JointModel& j = arm.joints[i];
    const Eigen::Isometry3d& next =
        i + 1 < arm.joints.size() ? arm.joints[i + 1].T_parent_joint : arm.T_flange_tool;
    const KDL::Joint joint(j.name, KDL::Vector::Zero(),
                           KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z()), KDL::Joint::RotAxis);
    chain.addSegment(KDL::Segment(j.name + "_link", joint, to_kdl(next)));
  }
  return chain;
}

}  // namespace bimanip::bench
