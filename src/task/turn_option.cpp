#include "bimanip/task/turn_option.hpp"

#include <algorithm>
#include <cmath>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {
constexpr double kStepRad = M_PI / 12.0;  // 15 degrees between checked wrist poses
constexpr double kMaxJumpRad = 0.5;       // a larger change means another IK branch
}  // namespace

Arm f1_arm(const PlanningCell& cell, const CellConfig& c) {
  return cell.state(c.state[Arm::A1]).grasp.type == robot::GraspType::F1 ? Arm::A1 : Arm::A2;
}

std::optional<JointVector> follow_wrist_turn(const GraspOracle& oracle, Arm arm,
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

namespace {

// The configuration after the f1 arm's wrist turned by a1 and the f2 arm's by a2 quarters
// (either may be 0), or nothing if the table lacks an end state or the arms would touch.
std::optional<CellConfig> after_turn(const PlanningCell& cell, const CellConfig& before, Arm f1,
                                     int quarter_turns, const std::optional<JointVector>& q1_end,
                                     const std::optional<JointVector>& q2_end, int a2) {
  const Arm f2 = other(f1);
  const ArmState& s1 = cell.state(before.state[f1]);
  const ArmState& s2 = cell.state(before.state[f2]);
  // The f2 side's turn turns the whole cube about the f1 face's normal.
  const Placement p = Placement::from_index(before.placement);
  const int placement =
      Placement{p.position, rotated_orientation(p.orientation, s1.grasp.face, a2)}.index();
  const int id1 =
      cell.find_state(f1, placement, turned(s1.grasp, quarter_turns), q1_end ? *q1_end : s1.q);
  const int id2 = cell.find_state(f2, placement, s2.grasp, q2_end ? *q2_end : s2.q);
  if (id1 < 0 || id2 < 0) return std::nullopt;  // an end pose the table does not know: skip it
  if (!cell.compatible(id1, id2)) return std::nullopt;  // the arms would touch at the end
  CellConfig c{placement, {}};
  c.state[f1] = id1;
  c.state[f2] = id2;
  return c;
}

}  // namespace

void enumerate_turns(const PlanningCell& cell, const CellConfig& before, cube::FaceTurn turn,
                     std::vector<TurnOption>& out) {
  out.clear();
  const Arm f1 = f1_arm(cell, before);
  const Arm f2 = other(f1);
  const int id1 = before.state[f1];
  const int id2 = before.state[f2];
  const int q = turn.quarter_turns;
  const auto& motion = cell.motion();
  const bool f1_only = cell.supported(before.placement);  // the whole cube cannot turn there
  for (int signed_q : {1, -1, 2, -2}) {
    if ((signed_q % 4 + 4) % 4 != q) continue;
    for (const Arm turner : {f1, f2}) {
      if (turner == f2 && f1_only) continue;
      const int id = turner == f1 ? id1 : id2;
      const auto& q_end = cell.wrist_turn_end(id, signed_q);
      if (!q_end) continue;
      const auto after = turner == f1 ? after_turn(cell, before, f1, q, q_end, {}, 0)
                                      : after_turn(cell, before, f1, q, {}, q_end, signed_q);
      if (!after) continue;
      const JointVector& q0 = cell.state(id).q;
      TurnOption opt{turner, signed_q, q0, *q_end, *after, motion.turn_s(turner, q0, *q_end)};
      out.push_back(opt);
    }
  }
  // A half turn split into two opposite quarter turns of both wrists at once.
  if (q != 2 || f1_only) return;
  for (int half : {1, -1}) {
    const auto& q1_end = cell.wrist_turn_end(id1, half);
    const auto& q2_end = cell.wrist_turn_end(id2, half);
    if (!q1_end || !q2_end) continue;
    // Made one wrist after the other (an executor may), the arms pass the f1 arm's quarter turn.
    if (!after_turn(cell, before, f1, (half + 4) % 4, q1_end, {}, 0)) continue;
    const auto after = after_turn(cell, before, f1, q, q1_end, q2_end, half);
    if (!after) continue;
    const JointVector& q1 = cell.state(id1).q;
    const JointVector& q2 = cell.state(id2).q;
    TurnOption opt{f1, half, q1, *q1_end, *after, 0.0};
    opt.partner_quarters = half;
    opt.partner_from = q2;
    opt.partner_to = *q2_end;
    opt.cost_s = std::max(motion.turn_s(f1, q1, *q1_end), motion.turn_s(f2, q2, *q2_end));
    out.push_back(opt);
  }
}

}  // namespace bimanip::task
