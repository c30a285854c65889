#include "joint_path.hpp"

#include <fmt/format.h>

namespace bimanip::skill::library {

JointPath::JointPath(CellIo& io, Arm arm, skill::ConfigPath path, skill::Signal<double> point,
                     bool exact_last)
    : io_(&io), arm_(arm), path_(std::move(path)), point_(point), exact_last_(exact_last) {
  if (!path_.empty()) {
    const effector::JointVector q = path_.back();
    T_world_goal_ = io.T_world_base(arm) * io.controller(arm).kinematics().T_base_tool(q);
  }
}

skill::Flow JointPath::flow() const {
  CellIo* io = io_;
  const Arm arm = arm_;
  const skill::ConfigPath path = path_;
  const skill::Signal<double> point = point_;
  control::JointPathOptions options;
  options.exact_last_segment = exact_last_;
  return {fmt::format("one joint trajectory through {} via-points, blended past them{}",
                      path.size(), exact_last_ ? " but into the last segment" : ""),
          {point},
          [=](skill::FlowContext& c) {
            auto& ctl = io->controller(arm);
            if (c.entered) {
              c.x.set(point, 0.0);
              ctl.move_joint_path({path.begin(), path.end()}, options);
              return;
            }
            c.x.set(point, static_cast<double>(ctl.path_heading_for()));
          }};
}

skill::Guard JointPath::on_last_segment(const std::string& name) const {
  return skill::Guard::above(name, point_, static_cast<double>(path_.size()) - 1.5);
}

skill::Guard JointPath::arrived(const std::string& name, ArrivalTolerance tol) const {
  const double last = static_cast<double>(path_.size()) - 1;
  const skill::Signal<double> point = point_;
  const skill::Signal<Eigen::Isometry3d> pose = io_->signals(arm_).tool_pose;
  const Eigen::Isometry3d goal = T_world_goal_;
  const skill::Guard at_goal = skill::Guard::custom(
      "at_goal_pose",
      fmt::format("point = {:g} and measured tool pose within {:g} m, {:g} rad of the goal", last,
                  tol.position_m, tol.angle_rad),
      {point, pose}, [=](const skill::GuardContext& c) {
        if (c.x.get(point) < last - 0.5) return false;
        const Eigen::Isometry3d T = c.x.get(pose);
        const double dp = (T.translation() - goal.translation()).norm();
        const double da = Eigen::AngleAxisd(goal.linear().transpose() * T.linear()).angle();
        return dp <= tol.position_m && da <= tol.angle_rad;
      });
  return (motion_finished(*io_, arm_, "motion_done") && at_goal).named(name);
}

}  // namespace bimanip::skill::library
