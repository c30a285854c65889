#include "bimanip/robot/grasp_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "robot/text.hpp"

namespace bimanip::robot {
namespace {

using text::degrees;
using text::fixed;

}  // namespace

const char* to_string(GraspCheck::Reason reason) {
  switch (reason) {
    case GraspCheck::Reason::Feasible:
      return "feasible";
    case GraspCheck::Reason::JawWidth:
      return "jaw_width";
    case GraspCheck::Reason::OutOfReach:
      return "out_of_reach";
    case GraspCheck::Reason::JointLimit:
      return "joint_limit";
    case GraspCheck::Reason::Collision:
      return "collision";
    case GraspCheck::Reason::TurnLimit:
      return "turn_limit";
  }
  return "unknown";
}

std::vector<TurnGraspPair> turn_grasp_pairs(Face face, const GraspGeometry& geometry) {
  std::vector<TurnGraspPair> out;
  const auto holders = grasps_from(GraspType::F2, opposite(face), geometry);
  const auto turners = grasps_from(GraspType::F1, face, geometry);
  for (int holder_arm = 0; holder_arm < 2; ++holder_arm)
    for (const Grasp& h : holders)
      for (const Grasp& t : turners) out.push_back({holder_arm, h, t});
  return out;
}

GraspFeasibility::GraspFeasibility(const CellKinematics& cell)
    : GraspFeasibility(cell, Options{}) {}

GraspFeasibility::GraspFeasibility(const CellKinematics& cell, Options options)
    : cell_(cell), options_(options) {}

GraspFeasibility::Gap GraspFeasibility::gap(const ArmCapsules& x, const ArmCapsules& y) const {
  Gap g{INFINITY, 0, 0};
  for (int a = 0; a < x.count; ++a)
    for (int b = 0; b < y.count; ++b) {
      const double c = clearance(x.capsules[std::size_t(a)], y.capsules[std::size_t(b)]);
      if (c < g.clearance_m) g = {c, a, b};
    }
  return g;
}

GraspCheck GraspFeasibility::check(const Eigen::Isometry3d& T_world_cube,
                                   const std::array<const Grasp*, 2>& grasps,
                                   const std::array<JointVector, 2>* prefer) const {
  return solve(T_world_cube, grasps, prefer, -1, 0);
}

GraspCheck GraspFeasibility::check_turn(const Eigen::Isometry3d& T_world_cube,
                                        const TurnGraspPair& pair, int quarter_turns,
                                        const std::array<JointVector, 2>* prefer) const {
  std::array<const Grasp*, 2> grasps{};
  grasps[std::size_t(pair.holder_arm)] = &pair.holder;
  grasps[std::size_t(1 - pair.holder_arm)] = &pair.turner;
  return solve(T_world_cube, grasps, prefer, 1 - pair.holder_arm, quarter_turns);
}

GraspCheck GraspFeasibility::solve(const Eigen::Isometry3d& T_world_cube,
                                   const std::array<const Grasp*, 2>& grasps,
                                   const std::array<JointVector, 2>* prefer, int turner,
                                   int quarter_turns) const {
  GraspCheck out;
  const auto arm_name = [&](int i) { return cell_.arm(i).model().name; };
  std::array<std::vector<JointVector>, 2> solutions;
  for (int i = 0; i < 2; ++i) {
    const Grasp& g = *grasps[std::size_t(i)];
    const GripperModel& gripper = cell_.arm(i).model().gripper;
    if (g.jaw_opening_m < gripper.min_width_m || g.jaw_opening_m > gripper.max_width_m) {
      out.reason = GraspCheck::Reason::JawWidth;
      out.message = arm_name(i) + " (" + grasp_name(g.id) + "): the jaws open " +
                    fixed(gripper.min_width_m, 3) + ".." + fixed(gripper.max_width_m, 3) +
                    " m, the grasp needs " + fixed(g.jaw_opening_m, 4) + " m";
      return out;
    }
    IkFailure failure{IkFailure::Reason::OutOfReach, ""};
    solutions[std::size_t(i)] = cell_.arm(i).inverse_all(
        cell_.T_base_tool_for(i, T_world_cube * g.T_cube_feature), &failure);
    if (solutions[std::size_t(i)].empty()) {
      out.reason = failure.reason == IkFailure::Reason::JointLimit ? GraspCheck::Reason::JointLimit
                                                                   : GraspCheck::Reason::OutOfReach;
      out.message = arm_name(i) + " (" + grasp_name(g.id) + "): " + failure.message;
      return out;
    }
    if (prefer != nullptr) {
      const JointVector& p = (*prefer)[std::size_t(i)];
      std::sort(solutions[std::size_t(i)].begin(), solutions[std::size_t(i)].end(),
                [&](const JointVector& a, const JointVector& b) {
                  return (a - p).squaredNorm() < (b - p).squaredNorm();
                });
    }
  }

  // Among the solution pairs, the first clear one wins; otherwise report the failure that got
  // furthest (a turn-limit after a clear grasp beats a collision; the least deep collision).
  std::array<double, 2> width{grasps[0]->jaw_opening_m, grasps[1]->jaw_opening_m};
  double best_collision = -std::numeric_limits<double>::infinity();
  bool turn_limited = false;
  const auto collision = [&](const Gap& g, const ArmCapsules& x, const ArmCapsules& y,
                             const char* when) {
    if (turn_limited || g.clearance_m <= best_collision) return;
    best_collision = g.clearance_m;
    out.reason = GraspCheck::Reason::Collision;
    out.message = std::string("collision") + when + ": " + arm_name(0) + " " +
                  x.names[std::size_t(g.a)] + " vs " + arm_name(1) + " " +
                  y.names[std::size_t(g.b)] + " (clearance " + fixed(g.clearance_m, 4) +
                  " m, needed " + fixed(options_.min_clearance_m, 4) + " m)";
  };
  for (const JointVector& q0 : solutions[0]) {
    const ArmCapsules c0 = cell_.capsules(0, q0, width[0]);
    for (const JointVector& q1 : solutions[1]) {
      const ArmCapsules c1 = cell_.capsules(1, q1, width[1]);
      const Gap g = gap(c0, c1);
      if (g.clearance_m < options_.min_clearance_m) {
        collision(g, c0, c1, "");
        continue;
      }
      std::array<JointVector, 2> q{q0, q1};
      if (turner < 0) {
        out = {GraspCheck::Reason::Feasible, "", q, g.clearance_m};
        return out;
      }
      // The turn is a rotation about the face normal; joint 6 must lie along it.
      const JointVector& qt = q[std::size_t(turner)];
      const ArmModel& m = cell_.arm(turner).model();
      const Eigen::Vector3d axis6 = cell_.T_world_base(turner).linear() *
                                    cell_.arm(turner).T_base_joints(qt)[5].linear() *
                                    m.joints[5].axis;
      const Eigen::Vector3d n =
          T_world_cube.linear() * face_normal(grasps[std::size_t(turner)]->id.face);
      const double c = axis6.dot(n);
      if (std::abs(c) < 1.0 - 1e-9) {
        out.reason = GraspCheck::Reason::TurnLimit;
        out.message = arm_name(turner) + ": joint 6 is not along the face normal";
        turn_limited = true;
        continue;
      }
      const JointModel& j6 = m.joints[5];
      const int variants = ((quarter_turns % 4) + 4) % 4 == 2 ? 2 : 1;
      for (int v = 0; v < variants; ++v) {
        const double phi = face_turn_angle(quarter_turns, v == 1);
        const double q6_end = qt[5] + phi * c;
        if (q6_end < j6.lower_rad || q6_end > j6.upper_rad) {
          out.reason = GraspCheck::Reason::TurnLimit;
          out.message = arm_name(turner) + " " + j6.name + " would turn from " +
                        fixed(degrees(qt[5]), 1) + " to " + fixed(degrees(q6_end), 1) +
                        " deg, beyond its range " + fixed(degrees(j6.lower_rad), 1) + ".." +
                        fixed(degrees(j6.upper_rad), 1) + " deg";
          turn_limited = true;
          continue;
        }
        double worst = g.clearance_m;
        bool clear = true;
        for (double fraction : {0.5, 1.0}) {
          std::array<JointVector, 2> qm = q;
          qm[std::size_t(turner)][5] = qt[5] + fraction * phi * c;
          const ArmCapsules m0 = turner == 0 ? cell_.capsules(0, qm[0], width[0]) : c0;
          const ArmCapsules m1 = turner == 1 ? cell_.capsules(1, qm[1], width[1]) : c1;
          const Gap gm = gap(m0, m1);
          worst = std::min(worst, gm.clearance_m);
          if (gm.clearance_m < options_.min_clearance_m) {
            collision(gm, m0, m1, " during the turn");
            clear = false;
            break;
          }
        }
        if (clear) {
          out = {GraspCheck::Reason::Feasible, "", q, worst};
          return out;
        }
      }
    }
  }
  return out;
}

std::array<FaceTurnFeasibility, 6> face_turn_feasibility(const GraspFeasibility& feasibility,
                                                         const GraspGeometry& geometry,
                                                         const Eigen::Isometry3d& T_world_cube) {
  std::array<FaceTurnFeasibility, 6> out;
  for (std::size_t f = 0; f < 6; ++f) {
    FaceTurnFeasibility& face = out[f];
    face.face = kAllFaces[f];
    int furthest = -1;
    for (const TurnGraspPair& pair : turn_grasp_pairs(face.face, geometry)) {
      ++face.pairs_checked;
      FeasibleTurnPair ok{pair, {}, {}, 0.0};
      GraspCheck failed;  // the failure that got furthest, over the three turns
      for (int turns = 1; turns <= 3; ++turns) {
        GraspCheck r = feasibility.check_turn(T_world_cube, pair, turns);
        if (!r.feasible()) {
          if (failed.feasible() || int(r.reason) > int(failed.reason)) failed = std::move(r);
          continue;
        }
        if (ok.quarter_turns.empty()) {
          ok.q = r.q;
          ok.clearance_m = r.clearance_m;
        }
        ok.quarter_turns.push_back(turns);
      }
      if (ok.quarter_turns.empty()) {
        ++face.failures_by_reason[std::size_t(failed.reason)];
        if (int(failed.reason) > furthest) {
          furthest = int(failed.reason);
          face.example_failure = failed.message;
        }
      }
      if (!ok.quarter_turns.empty()) face.feasible.push_back(std::move(ok));
    }
  }
  return out;
}

Eigen::Matrix<double, 6, 1> loop_closure_residual(
    const CellKinematics& cell, const std::array<JointVector, 2>& q,
    const std::array<Eigen::Isometry3d, 2>& T_cube_feature) {
  const Eigen::Isometry3d T_world_cube_0 = cell.T_world_tool(0, q[0]) * T_cube_feature[0].inverse();
  const Eigen::Isometry3d T_world_cube_1 = cell.T_world_tool(1, q[1]) * T_cube_feature[1].inverse();
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = T_world_cube_0.translation() - T_world_cube_1.translation();
  const Eigen::AngleAxisd aa(T_world_cube_0.linear() * T_world_cube_1.linear().transpose());
  r.tail<3>() = aa.axis() * aa.angle();
  return r;
}

}  // namespace bimanip::robot
