#include "bimanip/task/turn_option.hpp"

#include <cmath>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {
constexpr double kStepRad = M_PI / 12.0;  // 15 degrees between checked wrist poses
constexpr double kMaxJumpRad = 0.5;       // a larger change means another IK branch
}  // namespace

int f1_arm(const PlanningCell& cell, const CellConfig& c) {
  return cell.state(c.state[0]).grasp.type == GraspType::F1 ? 0 : 1;
}

std::optional<JointVector> follow_wrist_turn(const GraspOracle& oracle, int arm,
                                             const JointVector& q_start, double angle_rad) {
  const Eigen::Isometry3d T_start = oracle.forward(arm, q_start);
  const int steps = static_cast<int>(std::ceil(std::abs(angle_rad) / kStepRad));
  JointVector q = q_start;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Isometry3d T =
        T_start * Eigen::AngleAxisd(angle_rad * k / steps, Eigen::Vector3d::UnitZ());
    const auto next = oracle.nearest(arm, T, q);
    if (!next || (*next - q).cwiseAbs().maxCoeff() > kMaxJumpRad) return std::nullopt;
    q = *next;
  }
  return q;
}

void enumerate_turns(const PlanningCell& cell, const CellConfig& before, cube::FaceTurn turn,
                     std::vector<TurnOption>& out) {
  out.clear();
  const int f1 = f1_arm(cell, before);
  const int f2 = 1 - f1;
  const ArmState& s1 = cell.state(before.state[static_cast<std::size_t>(f1)]);
  const ArmState& s2 = cell.state(before.state[static_cast<std::size_t>(f2)]);
  const Grasp g1_after = turned(s1.grasp, turn.quarter_turns);
  const int q = turn.quarter_turns;
  for (int signed_q : {1, -1, 2, -2}) {
    if ((signed_q % 4 + 4) % 4 != q) continue;
    for (int turner : {f1, f2}) {
      const ArmState& s = turner == f1 ? s1 : s2;
      const auto& q_end =
          cell.wrist_turn_end(before.state[static_cast<std::size_t>(turner)], signed_q);
      if (!q_end) continue;
      TurnOption opt{turner, signed_q, s.q, *q_end, {}, cell.motion().turn_s(turner, s.q, *q_end)};
      int placement = before.placement;
      int id1 = -1;
      int id2 = -1;
      if (turner == f1) {
        id1 = cell.find_state(f1, placement, g1_after, *q_end);
        id2 = before.state[static_cast<std::size_t>(f2)];
      } else {
        const Placement p = Placement::from_index(before.placement);
        placement =
            Placement{p.position, rotated_orientation(p.orientation, s1.grasp.side, signed_q)}
                .index();
        id1 = cell.find_state(f1, placement, g1_after, s1.q);
        id2 = cell.find_state(f2, placement, s2.grasp, *q_end);
      }
      if (id1 < 0 || id2 < 0) continue;          // the end pose is not one the table knows: skip it
      if (!cell.compatible(id1, id2)) continue;  // the arms would touch at the end of the turn
      opt.after.placement = placement;
      opt.after.state[static_cast<std::size_t>(f1)] = id1;
      opt.after.state[static_cast<std::size_t>(f2)] = id2;
      out.push_back(opt);
    }
  }
}

}  // namespace bimanip::task
