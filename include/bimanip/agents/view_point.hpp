#pragma once
// Where a camera looks from, and the phase that takes the arms there.

#include <optional>
#include <string>
#include <vector>

#include "bimanip/agents/task.hpp"
#include "bimanip/robot/arm_model.hpp"

namespace bimanip::agents {

// Where a camera looks from: an eye-in-hand camera after its arm moved to `q` (no motion when
// `q` is empty, e.g. the global camera).
struct ViewPoint {
  std::string camera = "global";
  Arm arm = Arm::A1;
  std::optional<effector::JointVector> q;
  std::vector<effector::JointVector> via;  // visited on the way to q (and back, reversed)
};

// One phase moving each view's arm (those with a q) through its via-points to its q, the jaws
// narrowed first (wide open they would sweep a cube off its post on the way).
Phase views_phase(const robot::CellModel& cell, const std::string& stage, const std::string& name,
                  const std::vector<ViewPoint>& views);

}  // namespace bimanip::agents
