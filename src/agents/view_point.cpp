#include "bimanip/agents/view_point.hpp"

#include "bimanip/skill/parameters.hpp"

namespace bimanip::agents {

Phase views_phase(const robot::CellModel& cell, const std::string& stage, const std::string& name,
                  const std::vector<ViewPoint>& views) {
  Phase p{stage, name, {}, {}};
  for (const ViewPoint& v : views) {
    if (!v.q) continue;
    const double narrow = cell.arms[index(v.arm)].gripper.min_width_m + 0.003;
    skill::ConfigPath path(v.via.begin(), v.via.end());
    path.emplace_back(*v.q);
    SkillCommand move{0, "move", name, {}, 30.0};
    move.parameters.set("path", path).set("jaw_width_m", narrow);
    p.skills.push_back({v.arm, move});
  }
  return p;
}

}  // namespace bimanip::agents
