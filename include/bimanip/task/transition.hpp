#pragma once
// The ways the arms get from the grasps of one face turn to those of the next, each a short
// sequence of single-arm operations in which the other arm holds the cube:
//   slide      open, shift one layer along the axis (f1 <-> f2 on the same side), close;
//   full       release, retract, move, approach another side or roll, grasp;
//   transfer   the other arm releases, the holder moves the cube to another placement of the
//              shared workspace, the other arm grasps again there.
// Plus the first grasps from the arms' home poses (through a transfer when the first turn
// cannot happen at the start placement) and the final release (the cube put back at home).

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "bimanip/task/planning_cell.hpp"

namespace bimanip::task {

enum class OpKind { Grasp, Slide, FullRegrasp, Transfer, Release };
std::string_view op_kind_name(OpKind kind);

// A state id meaning "no arm state": the arm is at its home pose, holding nothing.
inline constexpr int kHome = -1;

struct Operation {
  OpKind kind = OpKind::Grasp;
  Arm arm = Arm::A1;       // the arm that changes its grasp (Transfer: the holder moving the cube)
  int from_state = kHome;  // kHome: the arm comes from its home pose (Grasp)
  int to_state = kHome;    // kHome: the arm goes home (Release)
  int other_from = kHome;  // Transfer: the other arm lets go of other_from (kHome: it was free) ...
  int other_to = kHome;    // ... and grasps other_to at the new placement (kHome: it stays free)
  double cost_s = 0.0;  // what the operation adds to the plan's time
  // The arm's free motion (Grasp: the reach; Release: opening and retracting) starts together
  // with the previous operation's, by the other arm: cost_s is only what it adds beyond it.
  bool with_previous = false;
};

struct Transition {
  std::array<Operation, 3> ops{};
  int count = 0;
  double cost_s = 0.0;
  void add(const Operation& op) {
    ops[static_cast<std::size_t>(count++)] = op;
    cost_s += op.cost_s;
  }
};

// Every transition choice of the model from `from` to `to` (both: both arms holding), appended
// to `out` (cleared first). Infeasible ones (jaws that would collide midway) are not produced.
void enumerate_transitions(const PlanningCell& cell, const CellConfig& from, const CellConfig& to,
                           std::vector<Transition>& out);
// The cost of the cheapest of those (infinity if none), without building them: the planner's
// inner loop. Must agree with the minimum over enumerate_transitions (tested).
double cheapest_transition_cost(const PlanningCell& cell, const CellConfig& from,
                                const CellConfig& to);
// The first grasps: from the home poses (cube at the start placement) to `to`; both arms reach
// at once, the second grasps once the first holds.
void enumerate_initial(const PlanningCell& cell, const CellConfig& to,
                       std::vector<Transition>& out);
// Both arms let go and retract after the last turn: at once on the home site (where the post
// holds the cube). Away from it one arm first lets go and the other carries the cube back to a
// home placement (any orientation) and puts it down there; nullopt when neither can with the
// grasp it holds.
std::optional<Transition> final_release(const PlanningCell& cell, const CellConfig& last);

// Gripper closures an operation makes.
int closures(const Operation& op);

}  // namespace bimanip::task
