#include "bimanip/task/fixed_rule_planner.hpp"

#include <algorithm>

#include "bimanip/task/manipulation_planner.hpp"

namespace bimanip::task {
namespace {

// The transition of the fixed rule: every arm whose grasp changes does a full re-grasp (a
// transfer first when the placement changes); the first such choice of the model's list.
std::optional<Transition> first_without_slides(const std::vector<Transition>& options) {
  for (const auto& t : options) {
    bool all_full = true;
    for (int i = 0; i < t.count; ++i)
      all_full = all_full && t.ops[static_cast<std::size_t>(i)].kind != OpKind::Slide;
    if (all_full) return t;
  }
  return std::nullopt;
}

std::optional<Transition> full_handover(const PlanningCell& cell, const CellConfig& from,
                                        const CellConfig& to, std::vector<Transition>& scratch) {
  enumerate_transitions(cell, from, to, scratch);
  return first_without_slides(scratch);
}

// The turn of the fixed rule: one wrist, the f1 arm's, positive half turns first; the f2 arm only
// if the f1 wrist cannot. Never split (both wrists at once turn the cube out of its orientation).
std::optional<TurnOption> fixed_turn(const PlanningCell& cell, const CellConfig& c,
                                     cube::FaceTurn move, std::vector<TurnOption>& scratch) {
  enumerate_turns(cell, c, move, scratch);
  const Arm f1 = f1_arm(cell, c);
  for (const auto& opt : scratch)
    if (opt.turner == f1 && !opt.split()) return opt;
  for (const auto& opt : scratch)
    if (!opt.split()) return opt;
  return std::nullopt;
}

}  // namespace

ManipulationPlan plan_fixed(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves) {
  bool complete = false;
  ManipulationPlan plan = plan_shell(cell, moves, "fixed", complete);
  if (complete) return plan;

  std::vector<Transition> transitions;
  std::vector<TurnOption> turns;
  std::optional<CellConfig> at;  // after the previous turn
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const auto& ready = cell.turn_ready(moves[k].face);
    const int here = at ? at->placement : cell.start_placement();
    // Fixed preference: the cube where it is, else the other placements in index order.
    std::vector<const CellConfig*> candidates;
    for (const auto& c : ready)
      if (c.placement == here) candidates.push_back(&c);
    for (const auto& c : ready)
      if (c.placement != here) candidates.push_back(&c);
    bool done = false;
    for (const CellConfig* c : candidates) {
      std::optional<Transition> via;
      if (at) {
        via = full_handover(cell, *at, *c, transitions);
      } else {
        enumerate_initial(cell, *c, transitions);
        via = first_without_slides(transitions);
      }
      if (!via) continue;
      const auto turn = fixed_turn(cell, *c, moves[k], turns);
      if (!turn) continue;
      if (at)
        plan.between.push_back(*via);
      else
        plan.initial = *via;
      plan.turns.push_back({moves[k], *c, *turn});
      at = turn->after;
      done = true;
      break;
    }
    if (!done) {
      plan.reason = "the fixed rule finds no grasps for turn " + std::to_string(k + 1) + " (" +
                    cube::face_letter(moves[k].face) + ")";
      return plan;
    }
  }
  const auto release = final_release(cell, *at);
  if (!release) {
    plan.reason = "the fixed rule cannot put the cube back at home after the last turn";
    return plan;
  }
  plan.release = *release;
  plan.feasible = true;
  total_time(plan);
  return plan;
}

}  // namespace bimanip::task
