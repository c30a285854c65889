#include "bimanip/task/via_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/straight_line_ik.hpp"
#include "bimanip/task/cell_grasp_oracle.hpp"

namespace bimanip::task {
namespace {

using effector::PerArm;

class ViaPlanner {
 public:
  ViaPlanner(const robot::CellModel& cell, const ViaPointOptions& o)
      : cell_(&cell), o_(o), cell_kinematics_(cell), oracle_(cell_kinematics_, kLookClearanceM) {}

  void fill(std::vector<SkillStep>& steps) {
    for (std::size_t i = 0; i < steps.size(); ++i) {
      SkillStep& s = steps[i];
      step_ = i;
      const std::optional<SkillStep>& last = last_[s.arm];
      s.via.clear();
      switch (s.skill) {
        case SkillKind::Reach:
          if (s.purpose != StepPurpose::Slide) add_route(s, last);
          // From the arm's start pose, twice as far back first: the motion straight to the far
          // point swept the gripper through the other arm holding the cube at the turning site.
          if (!last) add_if_reachable(s, 2 * o_.reach_far_m);
          // A route comes round at the far distance already: from its last waypoint straight on
          // to the route's end (a stop at the far point and back out cost 0.4 s a Reach).
          if (s.via.empty()) add_far_point(s);
          s.via.push_back(route_end(s));
          break;
        case SkillKind::Release:
          if (s.purpose != StepPurpose::Slide) add_far_point(s);
          break;
        case SkillKind::Transfer:
          add_carry(s, last);
          break;
        case SkillKind::Grasp:
        case SkillKind::Turn:
          break;
      }
      last_[s.arm] = s;
    }
  }

 private:
  [[nodiscard]] static Eigen::Isometry3d back_off(const SkillStep& s, double d) {
    return s.T_world_tool * Eigen::Translation3d(0, 0, -d);
  }

  [[nodiscard]] std::optional<JointVector> ik(Arm arm, const Eigen::Isometry3d& T_world_tool,
                                              const JointVector& seed,
                                              robot::IkFailure* failure = nullptr) const {
    return kin(arm).inverse_nearest(cell_->T_world_base[index(arm)].inverse() * T_world_tool, seed,
                                    failure);
  }

  [[nodiscard]] JointVector require(Arm arm, const Eigen::Isometry3d& T, const JointVector& seed,
                                    const std::string& check) const {
    robot::IkFailure failure{};
    const auto q = ik(arm, T, seed, &failure);
    if (!q)
      throw ViaPointError(
          step_, check,
          fmt::format("step {}: {}: {}: {}", step_, check, effector::name(arm), failure.message));
    return *q;
  }

  [[nodiscard]] const robot::ArmKinematics& kin(Arm arm) const {
    return cell_kinematics_.arm(index(arm));
  }

  // Where the arm's last step left it: a Release at the end of its way out.
  [[nodiscard]] std::optional<JointVector> standing(Arm arm) const {
    const std::optional<SkillStep>& last = last_[arm];
    if (!last) return std::nullopt;
    return last->skill == SkillKind::Release && !last->via.empty() ? last->via.back()
                                                                   : last->q_target;
  }

  // The pre-grasp pose, which the step cannot do without, or the look pose beside it.
  [[nodiscard]] JointVector route_end(const SkillStep& s) const {
    const Eigen::Isometry3d T_pre = back_off(s, o_.pre_grasp_offset_m);
    const JointVector pre = require(s.arm, T_pre, s.q_target, "pre_grasp_reachable");
    if (!o_.route_to_look_pose) return pre;
    // Where Reach's look would go from the pre-grasp pose: well inside the limits on the way, and
    // clear of the other arm where its last step left it (arm1's look pose met arm2's gripper on
    // seed 1 where the look from the pre-grasp pose was out of reach).
    const Eigen::Translation3d side(robot::eye_on_approach_axis(cell_->arms[index(s.arm)]));
    const auto look = robot::straight_line_in_reach(kin(s.arm), cell_->T_world_base[index(s.arm)],
                                                    pre, T_pre * side);
    if (!look) return pre;
    const std::optional<JointVector> other = standing(effector::other(s.arm));
    if (!other) return *look;
    const bool clear = s.arm == Arm::A1 ? oracle_.arms_clear(*look, *other, nullptr)
                                        : oracle_.arms_clear(*other, *look, nullptr);
    return clear ? *look : pre;
  }

  bool add_if_reachable(SkillStep& s, double d) {
    const auto q = ik(s.arm, back_off(s, d), s.q_target);
    if (q) s.via.push_back(*q);
    return q.has_value();
  }

  // reach_far_m back along the approach or, where a joint limit forbids it, halfway between
  // there and the pre-grasp pose (else none).
  void add_far_point(SkillStep& s) {
    if (o_.reach_far_m <= o_.pre_grasp_offset_m) return;
    if (!add_if_reachable(s, o_.reach_far_m))
      (void)add_if_reachable(s, (o_.reach_far_m + o_.pre_grasp_offset_m) / 2);
  }

  // The jaws' axis swings along the great circle from the old approach to the new one; the roll
  // about it is free (the one nearest the previous waypoint's joints). Nothing where a waypoint
  // is out of reach at every roll (the motion then goes straight).
  void add_route(SkillStep& s, const std::optional<SkillStep>& from) {
    if (!from || from->skill != SkillKind::Release || o_.reach_far_m <= 0) return;
    const Eigen::Matrix3d R0 = from->T_world_tool.linear();
    const Eigen::Vector3d z0 = R0.col(2), z1 = s.T_world_tool.linear().col(2);
    const Eigen::AngleAxisd swing(Eigen::Quaterniond::FromTwoVectors(z0, z1));
    const int n = static_cast<int>(std::ceil(swing.angle() / (M_PI / 6)));
    std::vector<JointVector> route;
    for (int k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      const JointVector straight = (1 - t) * from->q_target + t * s.q_target;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(t * swing.angle(), swing.axis()) * R0;
      const Eigen::Vector3d centre =
          (1 - t) * from->T_world_tool.translation() + t * s.T_world_tool.translation();
      std::optional<JointVector> best;
      for (int roll = -5; roll <= 6; ++roll) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = R * Eigen::AngleAxisd(roll * M_PI / 6, Eigen::Vector3d::UnitZ());
        T.translation() = centre - o_.reach_far_m * R.col(2);
        const auto next = ik(s.arm, T, straight);
        if (next && (!best || (*next - straight).cwiseAbs().maxCoeff() <
                                  (*best - straight).cwiseAbs().maxCoeff()))
          best = next;
      }
      if (!best) return;
      route.push_back(*best);
    }
    s.via.insert(s.via.end(), route.begin(), route.end());
  }

  // Lift off a support, across on the straight line (and the shortest rotation) between the two
  // tool poses, and down onto a support: the lift and the descent only where the cube stands on
  // one (from->supported, s.supported), the way between mid-air placements straight. Straight in
  // the joints where a waypoint is out of reach.
  void add_carry(SkillStep& s, const std::optional<SkillStep>& from) {
    const Eigen::Translation3d up(0, 0, o_.carry_lift_m);
    const Eigen::Isometry3d T1 = s.supported ? up * s.T_world_tool : s.T_world_tool;
    if (from) {
      Eigen::Isometry3d T0 = from->T_world_tool;
      JointVector q0 = from->q_target;
      if (from->supported) {
        T0 = up * T0;
        q0 = require(s.arm, T0, q0, "lift_reachable");
        s.via.push_back(q0);
      }
      const auto path =
          carry_line(kin(s.arm), cell_->T_world_base[index(s.arm)], T0, T1, q0, false);
      if (path) s.via.insert(s.via.end(), path->begin(), path->end());
    }
    if (s.supported) s.via.push_back(require(s.arm, T1, s.q_target, "carry_reachable"));
    s.via.push_back(s.q_target);
  }

  // A look pose keeps this far from the other arm (the capsule model; the run's transit check
  // pads the real geometry by less).
  static constexpr double kLookClearanceM = 0.03;

  const robot::CellModel* cell_;
  ViaPointOptions o_;
  robot::CellKinematics cell_kinematics_;
  CellGraspOracle oracle_;
  PerArm<std::optional<SkillStep>> last_;
  std::size_t step_ = 0;
};

}  // namespace

std::optional<std::vector<JointVector>> carry_line(const robot::ArmKinematics& kin,
                                                   const Eigen::Isometry3d& T_world_base,
                                                   const Eigen::Isometry3d& from,
                                                   const Eigen::Isometry3d& to,
                                                   const JointVector& q_from, bool include_end) {
  const Eigen::Quaterniond r0(from.linear()), r1(to.linear());
  const int n =
      static_cast<int>(std::max(std::ceil(r0.angularDistance(r1) / (M_PI / 9)),
                                std::ceil((to.translation() - from.translation()).norm() / 0.03)));
  // At least the end itself where it is asked for (the motion may be a turn of no length).
  return robot::straight_line_ik(kin, T_world_base, from, to, q_from,
                                 include_end ? std::max(1, n) : n, include_end, 0.5);
}

void add_via_points(const robot::CellModel& cell, std::vector<SkillStep>& steps,
                    const ViaPointOptions& options) {
  ViaPlanner(cell, options).fill(steps);
}

}  // namespace bimanip::task
