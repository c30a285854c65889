#include "bimanip/task/plan_output.hpp"

#include <fmt/format.h>

namespace bimanip::task {
namespace {

nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json pose(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vec(T.translation())}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

std::string turn_text(const cube::FaceTurn& t) {
  std::string s(1, cube::face_letter(t.face));
  if (t.quarter_turns == 2) s += '2';
  if (t.quarter_turns == 3) s += '\'';
  return s;
}

std::string details(const SkillStep& s) {
  switch (s.skill) {
    case SkillKind::Grasp:
      return fmt::format("{} on face {} roll {} approach ({:+.2f} {:+.2f} {:+.2f})",
                         robot::to_string(s.grasp.type), cube::face_letter(s.grasp.face),
                         s.grasp.roll, s.approach_world.x(), s.approach_world.y(),
                         s.approach_world.z());
    case SkillKind::Turn:
      return fmt::format("{}: {:+.0f} deg about ({:+.2f} {:+.2f} {:+.2f})", turn_text(s.move),
                         s.angle_rad * 180.0 / M_PI, s.axis_world.x(), s.axis_world.y(),
                         s.axis_world.z()) +
             (s.with_previous ? ", with the other wrist" : "");
    case SkillKind::Transfer:
      return fmt::format("cube to ({:+.3f} {:+.3f} {:+.3f})", s.T_world_cube.translation().x(),
                         s.T_world_cube.translation().y(), s.T_world_cube.translation().z());
    default:
      return "";
  }
}

}  // namespace

std::string turns_to_string(const std::vector<cube::FaceTurn>& turns) {
  std::string out;
  for (const auto& t : turns) {
    if (!out.empty()) out += ' ';
    out += turn_text(t);
  }
  return out;
}

nlohmann::json plan_to_json(const PlanningCell& cell, const ManipulationPlan& plan,
                            const std::vector<SkillStep>& steps) {
  const RegraspCounts r = plan.regrasps(cell);
  nlohmann::json j;
  j["strategy"] = plan.strategy;
  j["moves"] = turns_to_string(plan.moves);
  j["turns"] = plan.moves.size();
  j["feasible"] = plan.feasible;
  if (!plan.feasible) j["reason"] = plan.reason;
  j["estimated_time_s"] = plan.estimated_time_s;
  j["gripper_closures"] = plan.gripper_closures();
  j["regrasps"] = {
      {"full", r.full}, {"slide", r.slide}, {"transfer", r.transfer}, {"handover", r.handover}};
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const SkillStep& s = steps[i];
    nlohmann::json step{{"index", i},
                        {"skill", skill_name(s.skill)},
                        {"arm", index(s.arm) + 1},
                        {"purpose", purpose_name(s.purpose)},
                        {"start_s", s.start_s},
                        {"duration_s", s.duration_s},
                        {"q_target", vec(s.q_target)},
                        {"T_world_tool", pose(s.T_world_tool)}};
    if (s.skill == SkillKind::Grasp)
      step["grasp"] = {{"type", std::string(robot::to_string(s.grasp.type))},
                       {"face", std::string(1, cube::face_letter(s.grasp.face))},
                       {"roll", s.grasp.roll},
                       {"approach_world", vec(s.approach_world)}};
    if (s.skill == SkillKind::Turn)
      step["turn"] = {{"move", turn_text(s.move)},
                      {"axis_world", vec(s.axis_world)},
                      {"angle_rad", s.angle_rad},
                      {"with_previous", s.with_previous},
                      {"supported", s.supported}};
    if (s.skill == SkillKind::Transfer) step["T_world_cube"] = pose(s.T_world_cube);
    list.push_back(step);
  }
  j["steps"] = list;
  return j;
}

std::string plan_table(const PlanningCell& cell, const ManipulationPlan& plan,
                       const std::vector<SkillStep>& steps) {
  const RegraspCounts r = plan.regrasps(cell);
  std::string out = fmt::format("strategy {}: {} turns: {}\n", plan.strategy, plan.moves.size(),
                                turns_to_string(plan.moves));
  if (!plan.feasible) return out + "infeasible: " + plan.reason + "\n";
  out += fmt::format(
      "estimated robot time {:.2f} s, gripper closures {}, re-grasps: full {}, slide {}, "
      "transfer {}, hand-overs {}\n",
      plan.estimated_time_s, plan.gripper_closures(), r.full, r.slide, r.transfer, r.handover);
  out += fmt::format("{:>4} {:>8} {:>4} {:<9} {:<22} {}\n", "#", "t [s]", "arm", "skill", "purpose",
                     "parameters");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const SkillStep& s = steps[i];
    out += fmt::format("{:>4} {:>8.2f} {:>4} {:<9} {:<22} {}\n", i + 1, s.start_s, index(s.arm) + 1,
                       skill_name(s.skill), purpose_name(s.purpose), details(s));
  }
  return out;
}

}  // namespace bimanip::task
