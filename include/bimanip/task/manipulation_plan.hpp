#pragma once
// A planned execution of a face-turn sequence: the first grasps, then for each turn the
// configuration it starts from and how it is made, the transitions between turns, the release.

#include <string>
#include <vector>

#include "bimanip/task/transition.hpp"
#include "bimanip/task/turn_option.hpp"

namespace bimanip::task {

struct PlannedTurn {
  cube::FaceTurn move;
  CellConfig before;
  TurnOption option;
};

struct RegraspCounts {
  int full = 0;
  int slide = 0;
  int transfer = 0;
  int handover = 0;  // transitions after which the other arm holds the cube's body (f2)
};

struct ManipulationPlan {
  std::string strategy;
  std::vector<cube::FaceTurn> moves;
  bool feasible = false;
  std::string reason;  // why not, when infeasible
  Transition initial;
  std::vector<PlannedTurn> turns;
  std::vector<Transition> between;  // between[k]: from after turns[k] to before turns[k + 1]
  Transition release;
  double estimated_time_s = 0.0;

  [[nodiscard]] int gripper_closures() const;
  [[nodiscard]] RegraspCounts regrasps(const PlanningCell& cell) const;
};

// Sums the parts of a plan (initial, turns, transitions, release) into estimated_time_s.
void total_time(ManipulationPlan& plan);

}  // namespace bimanip::task
