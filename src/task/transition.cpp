#include "bimanip/task/transition.hpp"

#include <algorithm>
#include <limits>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {

const GraspId& grasp_of(const PlanningCell& cell, int state) { return cell.state(state).grasp; }

bool can_slide(const PlanningCell& cell, int a, int b) {
  const GraspId& ga = grasp_of(cell, a);
  const GraspId& gb = grasp_of(cell, b);
  return ga.face == gb.face && ga.roll == gb.roll && ga.type != gb.type;
}

double full_cost(const PlanningCell& cell, int a, int b) {
  const auto& t = cell.motion().times();
  return t.gripper_open_s + t.retract_s + cell.motion_s(a, b) + t.approach_s + t.gripper_close_s;
}

double slide_cost(const PlanningCell& cell, int a, int b) {
  const auto& t = cell.motion().times();
  return t.gripper_open_s + std::max(t.slide_s, cell.motion_s(a, b)) + t.gripper_close_s;
}

// The cheapest single-arm change from a to b at one placement (0 when a == b).
double cheapest_change(const PlanningCell& cell, int a, int b) {
  if (a == b) return 0.0;
  const double full = full_cost(cell, a, b);
  return can_slide(cell, a, b) ? std::min(full, slide_cost(cell, a, b)) : full;
}

// The single-arm operations taking `arm` from state a to state b at one placement.
int arm_options(const PlanningCell& cell, Arm arm, int a, int b, std::array<Operation, 2>& out) {
  if (a == b) return 0;
  int n = 0;
  if (can_slide(cell, a, b))
    out[static_cast<std::size_t>(n++)] = {.kind = OpKind::Slide,
                                          .arm = arm,
                                          .from_state = a,
                                          .to_state = b,
                                          .cost_s = slide_cost(cell, a, b)};
  out[static_cast<std::size_t>(n++)] = {.kind = OpKind::FullRegrasp,
                                        .arm = arm,
                                        .from_state = a,
                                        .to_state = b,
                                        .cost_s = full_cost(cell, a, b)};
  return n;
}

// Both arms change in turn at one placement: `first` moves while the other holds, then the other.
void same_placement(const PlanningCell& cell, const CellConfig& from, const CellConfig& to,
                    std::vector<Transition>& out) {
  PerArm<std::array<Operation, 2>> opts;
  PerArm<int> n{};
  for (const Arm arm : kArms)
    n[arm] = arm_options(cell, arm, from.state[arm], to.state[arm], opts[arm]);
  if (n[Arm::A1] == 0 && n[Arm::A2] == 0) {
    out.emplace_back();
    return;
  }
  for (const Arm f : kArms) {
    const Arm s = other(f);
    if (n[f] == 0) continue;
    // Midway the first arm already holds its new grasp and the second still its old one.
    if (n[s] > 0 && !cell.compatible(to.state[f], from.state[s])) continue;
    for (int i = 0; i < n[f]; ++i) {
      if (n[s] == 0) {
        Transition t;
        t.add(opts[f][static_cast<std::size_t>(i)]);
        out.push_back(t);
        continue;
      }
      for (int j = 0; j < n[s]; ++j) {
        Transition t;
        t.add(opts[f][static_cast<std::size_t>(i)]);
        t.add(opts[s][static_cast<std::size_t>(j)]);
        out.push_back(t);
      }
    }
    if (n[s] == 0) break;  // only one arm moves: one order
  }
}

// The holder keeps its grasp and carries the cube to the new placement; the other arm lets go
// and grasps its final state there; then the holder changes its grasp if it must.
void with_transfer(const PlanningCell& cell, const CellConfig& from, const CellConfig& to,
                   std::vector<Transition>& out) {
  const auto& t = cell.motion().times();
  for (const Arm h : kArms) {
    const Arm o = other(h);
    const ArmState& held = cell.state(from.state[h]);
    for (int mid : cell.states(h, to.placement, held.grasp)) {
      // Both hold the cube at the new placement before the holder changes its grasp.
      if (!cell.compatible(mid, to.state[o])) continue;
      const double carry =
          std::max(cell.motion_s(from.state[h], mid), cell.motion_s(from.state[o], to.state[o]));
      const Operation transfer{
          .kind = OpKind::Transfer,
          .arm = h,
          .from_state = from.state[h],
          .to_state = mid,
          .other_from = from.state[o],
          .other_to = to.state[o],
          .cost_s = t.gripper_open_s + t.retract_s + carry + t.approach_s + t.gripper_close_s};
      std::array<Operation, 2> opts;
      const int n = arm_options(cell, h, mid, to.state[h], opts);
      if (n == 0) {
        Transition tr;
        tr.add(transfer);
        out.push_back(tr);
      }
      for (int i = 0; i < n; ++i) {
        Transition tr;
        tr.add(transfer);
        tr.add(opts[static_cast<std::size_t>(i)]);
        out.push_back(tr);
      }
    }
  }
}

// Hand-over through a station: the holder h carries the cube (keeping its grasp) to a placement
// where the other arm o takes it with the grasp o needs in the end; o carries it to the final
// placement while h grasps its final state. Changes the axis both arms hold when the arms can
// only approach from their own side.
template <class Visit>
void through_stations(const PlanningCell& cell, const CellConfig& from, const CellConfig& to,
                      Visit&& visit) {
  const auto& t = cell.motion().times();
  const double fixed = t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
  for (const Arm h : kArms) {
    const Arm o = other(h);
    const GraspId& gh = grasp_of(cell, from.state[h]);
    const GraspId& go = grasp_of(cell, to.state[o]);
    for (int station : cell.stations(h, gh, go)) {
      if (station == from.placement || station == to.placement) continue;
      for (int mid : cell.states(h, station, gh)) {
        const double carry_h = cell.motion_s(from.state[h], mid);
        const double back_h = cell.motion_s(mid, to.state[h]);
        for (int x : cell.states(o, station, go)) {
          if (!cell.compatible(mid, x)) continue;
          const double first = fixed + std::max(carry_h, cell.motion_s(from.state[o], x));
          const double second = fixed + std::max(cell.motion_s(x, to.state[o]), back_h);
          visit(Operation{.kind = OpKind::Transfer,
                          .arm = h,
                          .from_state = from.state[h],
                          .to_state = mid,
                          .other_from = from.state[o],
                          .other_to = x,
                          .cost_s = first},
                Operation{.kind = OpKind::Transfer,
                          .arm = o,
                          .from_state = x,
                          .to_state = to.state[o],
                          .other_from = mid,
                          .other_to = to.state[h],
                          .cost_s = second});
        }
      }
    }
  }
}

// From the home pose to `state`; the first `overlap_s` of the reach happen while the previous
// operation (the other arm's) goes on.
Operation first_grasp(const PlanningCell& cell, Arm arm, int state, double overlap_s = 0.0) {
  const auto& t = cell.motion().times();
  const double reach =
      cell.motion().joint_motion_s(arm, cell.layout().home_q[arm], cell.state(state).q);
  return {.kind = OpKind::Grasp,
          .arm = arm,
          .to_state = state,
          .cost_s = std::max(0.0, reach - overlap_s) + t.approach_s + t.gripper_close_s,
          .with_previous = overlap_s > 0.0};
}

}  // namespace

std::string_view op_kind_name(OpKind kind) {
  switch (kind) {
    case OpKind::Grasp:
      return "grasp";
    case OpKind::Slide:
      return "slide";
    case OpKind::FullRegrasp:
      return "full";
    case OpKind::Transfer:
      return "transfer";
    case OpKind::Release:
      return "release";
  }
  return "?";
}

void enumerate_transitions(const PlanningCell& cell, const CellConfig& from, const CellConfig& to,
                           std::vector<Transition>& out) {
  out.clear();
  if (from.placement == to.placement)
    same_placement(cell, from, to, out);
  else
    with_transfer(cell, from, to, out);
  through_stations(cell, from, to, [&](const Operation& a, const Operation& b) {
    Transition t;
    t.add(a);
    t.add(b);
    out.push_back(t);
  });
}

double cheapest_transition_cost(const PlanningCell& cell, const CellConfig& from,
                                const CellConfig& to) {
  const auto& t = cell.motion().times();
  double best = std::numeric_limits<double>::infinity();
  through_stations(cell, from, to, [&](const Operation& a, const Operation& b) {
    best = std::min(best, a.cost_s + b.cost_s);
  });
  if (from.placement == to.placement) {
    const PerArm<int>& a = from.state;
    const PerArm<int>& b = to.state;
    constexpr Arm k1 = Arm::A1, k2 = Arm::A2;
    const bool order12 = a[k2] == b[k2] || cell.compatible(b[k1], a[k2]);
    const bool order21 = a[k1] == b[k1] || cell.compatible(b[k2], a[k1]);
    if (order12 || order21)
      best =
          std::min(best, cheapest_change(cell, a[k1], b[k1]) + cheapest_change(cell, a[k2], b[k2]));
    return best;
  }
  const double fixed = t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
  for (const Arm h : kArms) {
    const Arm o = other(h);
    const double other_motion = cell.motion_s(from.state[o], to.state[o]);
    for (int mid : cell.states(h, to.placement, grasp_of(cell, from.state[h]))) {
      if (!cell.compatible(mid, to.state[o])) continue;
      const double c = fixed + std::max(cell.motion_s(from.state[h], mid), other_motion) +
                       cheapest_change(cell, mid, to.state[h]);
      best = std::min(best, c);
    }
  }
  return best;
}

void enumerate_initial(const PlanningCell& cell, const CellConfig& to,
                       std::vector<Transition>& out) {
  out.clear();
  if (cell.is_start(to.placement)) {
    // Either arm first; the other reaches meanwhile and grasps once the first holds.
    for (const Arm first : kArms) {
      Transition t;
      t.add(first_grasp(cell, first, to.state[first]));
      t.add(first_grasp(cell, other(first), to.state[other(first)], t.cost_s));
      out.push_back(t);
    }
    return;
  }
  const auto& times = cell.motion().times();
  for (const Arm h : kArms) {
    const Arm o = other(h);
    const ArmState& final_state = cell.state(to.state[h]);
    for (int start = 0; start < kOrientations; ++start) {
      if (!cell.is_start(start)) continue;
      // One arm takes the cube at a start placement with its final grasp and carries it over.
      for (int pick : cell.states(h, start, final_state.grasp)) {
        Transition t;
        t.add(first_grasp(cell, h, pick));
        const double carry = cell.motion_s(pick, to.state[h]);
        t.add({.kind = OpKind::Transfer,
               .arm = h,
               .from_state = pick,
               .to_state = to.state[h],
               .cost_s = carry});
        t.add(first_grasp(cell, o, to.state[o], carry));
        out.push_back(t);
      }
      // Or with a grasp the start allows (the arms reach only some faces there): carried over,
      // the other arm takes its final grasp, then the holder changes to its own.
      const double reach_other =
          cell.motion().joint_motion_s(o, cell.layout().home_q[o], cell.state(to.state[o]).q);
      for (int g = 0; g < kGrasps; ++g) {
        const GraspId grasp = grasp_from_index(g);
        if (grasp == final_state.grasp) continue;
        for (int pick : cell.states(h, start, grasp)) {
          for (int mid : cell.states(h, to.placement, grasp)) {
            if (!cell.compatible(mid, to.state[o])) continue;
            std::array<Operation, 2> change;
            const int n = arm_options(cell, h, mid, to.state[h], change);
            const double carry = std::max(cell.motion_s(pick, mid), reach_other) +
                                 times.approach_s + times.gripper_close_s;
            for (int i = 0; i < n; ++i) {
              Transition t;
              t.add(first_grasp(cell, h, pick));
              t.add({.kind = OpKind::Transfer,
                     .arm = h,
                     .from_state = pick,
                     .to_state = mid,
                     .other_to = to.state[o],
                     .cost_s = carry});
              t.add(change[static_cast<std::size_t>(i)]);
              out.push_back(t);
            }
          }
        }
      }
    }
  }
}

std::optional<Transition> final_release(const PlanningCell& cell, const CellConfig& last) {
  const auto& t = cell.motion().times();
  const auto release = [&](Arm arm, int state) {
    return Operation{.kind = OpKind::Release,
                     .arm = arm,
                     .from_state = state,
                     .cost_s = t.gripper_open_s + t.retract_s};
  };
  // CellLayout: site 0 is home, where the post holds the cube once both let go.
  constexpr int kHomeSite = 0;
  if (Placement::from_index(last.placement).position == kHomeSite) {
    // On the post: both let go and retract at once.
    Transition tr;
    tr.add(release(Arm::A1, last.state[Arm::A1]));
    Operation second = release(Arm::A2, last.state[Arm::A2]);
    second.cost_s = 0.0;
    second.with_previous = true;
    tr.add(second);
    return tr;
  }
  std::optional<Transition> best;
  for (const Arm holder : kArms) {
    const int from = last.state[holder];
    for (int o = 0; o < kOrientations; ++o)
      for (int put : cell.states(holder, Placement{kHomeSite, o}.index(), cell.state(from).grasp)) {
        Transition tr;
        tr.add(release(other(holder), last.state[other(holder)]));
        tr.add({.kind = OpKind::Transfer,
                .arm = holder,
                .from_state = from,
                .to_state = put,
                .cost_s = cell.motion_s(from, put)});
        tr.add(release(holder, put));
        if (!best || tr.cost_s < best->cost_s) best = tr;
      }
  }
  return best;
}

int closures(const Operation& op) {
  return op.kind == OpKind::Release ? 0
                                    : (op.kind == OpKind::Transfer && op.other_to == kHome ? 0 : 1);
}

}  // namespace bimanip::task
