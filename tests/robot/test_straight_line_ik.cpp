#include <gtest/gtest.h>

#include "bimanip/robot/straight_line_ik.hpp"
#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

// A 5 cm straight move with a 10 degree turn of the tool: every point's forward kinematics lies
// on the segment, at its fraction, with the interpolated rotation.
TEST(StraightLineIk, EveryPointLiesOnTheLineAtItsFraction) {
  const CellModel& cell = test::repo_cell();
  const ArmKinematics kin(cell.arms[0]);
  const Eigen::Isometry3d& T_wb = cell.T_world_base[0];
  const JointVector q0 = (JointVector() << 0.1, -0.3, 0.4, 0.2, 0.5, 0.3).finished();
  const Eigen::Isometry3d from = T_wb * kin.T_base_tool(q0);
  const Eigen::Isometry3d to = Eigen::Translation3d(0.03, -0.02, 0.03) * from *
                               Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX());
  const auto line = straight_line_ik(kin, T_wb, from, to, q0, 5, true, 0.35);
  ASSERT_TRUE(line.has_value());
  ASSERT_EQ(line->size(), 5u);
  for (std::size_t k = 0; k < line->size(); ++k) {
    const double t = static_cast<double>(k + 1) / 5;
    const Eigen::Isometry3d T = T_wb * kin.T_base_tool((*line)[k]);
    EXPECT_LT((T.translation() - ((1 - t) * from.translation() + t * to.translation())).norm(),
              1e-6);
    const Eigen::Quaterniond r =
        Eigen::Quaterniond(from.linear()).slerp(t, Eigen::Quaterniond(to.linear()));
    EXPECT_LT(Eigen::AngleAxisd(r.toRotationMatrix().transpose() * T.linear()).angle(), 1e-6);
  }
  // Without the end point, one fewer; with joint steps held below what the line needs, none.
  EXPECT_EQ(straight_line_ik(kin, T_wb, from, to, q0, 5, false, 0.35)->size(), 4u);
  EXPECT_FALSE(straight_line_ik(kin, T_wb, from, to, q0, 5, true, 1e-4).has_value());
}

// In reach only well inside the limits: the end joints where every point keeps the margin, none
// where the line's end is nearer a limit than the margin (joint 2 driven to 0.02 rad of it).
TEST(StraightLineIk, InReachKeepsEveryJointTheMarginInsideItsLimits) {
  const CellModel& cell = test::repo_cell();
  const ArmKinematics kin(cell.arms[0]);
  const Eigen::Isometry3d& T_wb = cell.T_world_base[0];
  const JointVector q0 = (JointVector() << 0.1, -0.3, 0.4, 0.2, 0.5, 0.3).finished();
  JointVector q1 = q0;
  q1[1] = -0.35;
  const auto end = straight_line_in_reach(kin, T_wb, q0, T_wb * kin.T_base_tool(q1));
  ASSERT_TRUE(end.has_value());
  EXPECT_LT((*end - q1).cwiseAbs().maxCoeff(), 1e-6);
  JointVector q2 = q0;
  q2[1] = kin.model().joints[1].lower_rad + 0.02;
  EXPECT_FALSE(straight_line_in_reach(kin, T_wb, q0, T_wb * kin.T_base_tool(q2)).has_value());
  EXPECT_TRUE(straight_line_in_reach(kin, T_wb, q0, T_wb * kin.T_base_tool(q2), 0.01).has_value());
}

}  // namespace
}  // namespace bimanip::robot
