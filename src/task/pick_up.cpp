#include "bimanip/task/pick_up.hpp"

#include <fmt/format.h>

#include <limits>
#include <optional>

#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/task/cube_orientation.hpp"
#include "bimanip/task/grasp.hpp"

namespace bimanip::task {
namespace {

struct ArmReach {
  const robot::CellModel& cell;
  Arm arm;
  robot::ArmKinematics kin;

  [[nodiscard]] std::optional<JointVector> ik(const Eigen::Isometry3d& T_world_tool,
                                              const JointVector& seed,
                                              robot::IkFailure* failure = nullptr) const {
    return kin.inverse_nearest(cell.T_world_base[index(arm)].inverse() * T_world_tool, seed,
                               failure);
  }
};

// The face of the cube whose outward normal is nearest straight up.
cube::Face face_up(const Eigen::Isometry3d& T_world_cube) {
  return face_along(T_world_cube.linear().transpose() * Eigen::Vector3d::UnitZ());
}

SkillStep step(SkillKind kind, StepPurpose purpose, Arm arm, const GraspId& g, const JointVector& q,
               const Eigen::Isometry3d& T_world_tool, const Eigen::Isometry3d& T_world_cube) {
  SkillStep s;
  s.skill = kind;
  s.purpose = purpose;
  s.arm = arm;
  s.grasp = g;
  s.q_target = q;
  s.T_world_tool = T_world_tool;
  s.approach_world = T_world_tool.linear().col(2);
  s.T_world_cube = T_world_cube;
  s.supported = true;  // on the table, then on the post
  return s;
}

// The placement on the post for a cube held by `g`: of the 24 orientations at the handling pose,
// the one the arm reaches with its approach level or from above (from below the jaws would meet
// the post) nearest in joints to `from`.
std::optional<std::pair<int, JointVector>> placement(const ArmReach& r, const GraspId& g,
                                                     const robot::GraspGeometry& geometry,
                                                     const JointVector& from) {
  std::optional<std::pair<int, JointVector>> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int o = 0; o < kOrientations; ++o) {
    Eigen::Isometry3d T = r.cell.T_world_cube_home;
    T.linear() = orientation_matrix(o);
    const Eigen::Isometry3d T_tool = T * T_cube_tool(g, geometry);
    if (T_tool.linear().col(2).z() > 0.1) continue;
    const auto q = r.ik(T_tool, from);
    if (!q) continue;
    const double d = (*q - from).cwiseAbs().maxCoeff();
    if (d < best_d) {
      best_d = d;
      best = {{o, *q}};
    }
  }
  return best;
}

// The carry's joints: up off the table, on a straight line to beside the post at the height it
// comes down from (`side` of its axis, towards the arm), over the post, down onto it. A line
// straight from the table to over the post passed its top with the cube's lower corner (seed 6,
// the cube 0.24 m from the post). Throws PickUpError where a point is out of reach.
std::vector<JointVector> carry_path(const ArmReach& r, const SkillStep& grasp,
                                    const SkillStep& place, const PickUpOptions& o) {
  const Eigen::Translation3d up(0, 0, o.carry_lift_m);
  const Eigen::Isometry3d lifted = up * grasp.T_world_tool;
  const Eigen::Isometry3d over = up * place.T_world_tool;
  const double towards_arm =
      r.cell.T_world_base[index(r.arm)].translation().x() > place.T_world_cube.translation().x()
          ? 1.0
          : -1.0;
  const Eigen::Isometry3d beside = Eigen::Translation3d(towards_arm * o.beside_post_m, 0, 0) * over;
  std::vector<JointVector> path;
  JointVector q = grasp.q_target;
  const auto line = [&](const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                        const char* what) {
    const auto points = carry_line(r.kin, r.cell.T_world_base[index(r.arm)], from, to, q, true);
    if (!points)
      throw PickUpError(
          fmt::format("{}: the carry {} is out of reach", effector::name(r.arm), what));
    path.insert(path.end(), points->begin(), points->end());
    q = path.back();
  };
  line(grasp.T_world_tool, lifted, "off the table");
  line(lifted, beside, "to beside the post");
  line(beside, over, "over the post");
  path.push_back(place.q_target);
  return path;
}

// One arm's pick-up, or why not.
std::optional<PickUpPlan> try_arm(const ArmReach& r, const Eigen::Isometry3d& T_world_cube,
                                  const JointVector& q_now, const PickUpOptions& options,
                                  std::string& why) {
  const robot::GraspGeometry geometry(r.cell);
  const cube::Face up = face_up(T_world_cube);
  std::string last;
  for (int roll = 0; roll < 4; ++roll) {
    const GraspId g{robot::GraspType::F2, up, roll};
    const Eigen::Isometry3d T_grasp = T_world_cube * T_cube_tool(g, geometry);
    robot::IkFailure failure{};
    const auto q_grasp = r.ik(T_grasp, q_now, &failure);
    if (!q_grasp) {
      last = fmt::format("{} from above: {}", grasp_name(g), failure.message);
      continue;
    }
    const auto place = placement(r, g, geometry, *q_grasp);
    if (!place) {
      last =
          fmt::format("{}: no orientation on the post it can put the cube down in", grasp_name(g));
      continue;
    }
    PickUpPlan p;
    p.arm = r.arm;
    p.grasp = g;
    p.orientation = place->first;
    p.T_world_cube_placed = r.cell.T_world_cube_home;
    p.T_world_cube_placed.linear() = orientation_matrix(place->first);
    const Eigen::Isometry3d T_place = p.T_world_cube_placed * T_cube_tool(g, geometry);
    // The plans' via-points for the Reach's route and the Release's way out (the carry, which
    // add_via_points would make a straight line, has its own path round the post).
    p.steps = {
        step(SkillKind::Reach, StepPurpose::FirstGrasp, r.arm, g, *q_grasp, T_grasp, T_world_cube),
        step(SkillKind::Grasp, StepPurpose::FirstGrasp, r.arm, g, *q_grasp, T_grasp, T_world_cube),
        step(SkillKind::Release, StepPurpose::Release, r.arm, g, place->second, T_place,
             p.T_world_cube_placed)};
    SkillStep carry = step(SkillKind::Transfer, StepPurpose::Transfer, r.arm, g, place->second,
                           T_place, p.T_world_cube_placed);
    try {
      add_via_points(r.cell, p.steps, options.via);
      carry.via = carry_path(r, p.steps[1], carry, options);
    } catch (const std::runtime_error& e) {  // ViaPointError, PickUpError
      last = fmt::format("{}: {}", grasp_name(g), e.what());
      continue;
    }
    p.steps.insert(p.steps.begin() + 2, std::move(carry));
    p.steps.back().via.push_back(q_now);  // back to where it started, out of the plans' way
    return p;
  }
  const Eigen::Vector3d d =
      T_world_cube.translation() - r.cell.T_world_base[index(r.arm)].translation();
  why = fmt::format("{}: the cube {:.3f} m from its column: {}", effector::name(r.arm),
                    d.head<2>().norm(), last);
  return std::nullopt;
}

}  // namespace

PickUpPlan plan_pick_up(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                        const std::array<JointVector, 2>& q_now, const PickUpOptions& options) {
  const auto distance = [&](Arm a) {
    return (T_world_cube.translation() - cell.T_world_base[index(a)].translation())
        .head<2>()
        .norm();
  };
  const Arm first = distance(Arm::A1) <= distance(Arm::A2) ? Arm::A1 : Arm::A2;
  std::string reasons;
  for (const Arm a : {first, effector::other(first)}) {
    const ArmReach r{cell, a, robot::ArmKinematics(cell.arms[index(a)])};
    std::string why;
    if (auto p = try_arm(r, T_world_cube, q_now[index(a)], options, why)) return *p;
    reasons += (reasons.empty() ? "" : "; ") + why;
  }
  throw PickUpError("pick up: no arm can take the cube from the table: " + reasons);
}

}  // namespace bimanip::task
