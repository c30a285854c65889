#pragma once
// The same joint chain as a KDL::Chain (base -> tool), for the baseline solvers.

#include <kdl/chain.hpp>
#include <kdl/jntarray.hpp>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::bench {

[[nodiscard]] KDL::Chain kdl_chain(const robot::ArmModel& arm);

[[nodiscard]] KDL::Frame to_kdl(const Eigen::Isometry3d& T);
[[nodiscard]] KDL::JntArray to_kdl(const Eigen::Matrix<double, 6, 1>& q);
[[nodiscard]] Eigen::Matrix<double, 6, 1> from_kdl(const KDL::JntArray& a);

}  // namespace bimanip::bench
