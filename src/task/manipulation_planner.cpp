#include "bimanip/task/manipulation_planner.hpp"

#include <algorithm>
#include <limits>

#include "bimanip/task/turn_graph.hpp"

namespace bimanip::task {
namespace {

std::optional<Transition> cheapest(const std::vector<Transition>& options) {
  std::optional<Transition> best;
  for (const auto& t : options)
    if (!best || t.cost_s < best->cost_s) best = t;
  return best;
}

// One layer of the dynamic program: the best value of each node and where it came from.
struct Layer {
  std::vector<double> value;
  std::vector<int> from;  // pre: node of the previous post layer (-1: first grasps)
  std::vector<int> edge;  // post: index into the turn edges of node `from`
  void reset(std::size_t n) {
    value.assign(n, kNoPath);
    from.assign(n, -1);
    edge.assign(n, -1);
  }
};

// post[a] = min over pre nodes i and their turn edges i -> a of pre[i] + turn cost.
void relax_turns(const TurnGraph& graph, cube::FaceTurn move, const Layer& pre, Layer& post) {
  post.reset(pre.value.size());
  for (std::size_t i = 0; i < pre.value.size(); ++i) {
    if (pre.value[i] == kNoPath) continue;
    const auto& edges = graph.turns(move.face, static_cast<int>(i), move.quarter_turns);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto to = static_cast<std::size_t>(edges[e].to);
      const double v = pre.value[i] + edges[e].option.cost_s;
      if (v < post.value[to]) {
        post.value[to] = v;
        post.from[to] = static_cast<int>(i);
        post.edge[to] = static_cast<int>(e);
      }
    }
  }
}

// pre[j] = min over post nodes a of post[a] + cheapest transition a -> j (a dense min-plus
// product with the precomputed matrix).
void relax_transitions(const TurnGraph& graph, cube::Face from, cube::Face to, const Layer& post,
                       Layer& pre) {
  const auto& matrix = graph.transitions(from, to);
  const std::size_t m = graph.nodes(to).size();
  pre.reset(m);
  for (std::size_t a = 0; a < post.value.size(); ++a) {
    const double base = post.value[a];
    if (base == kNoPath) continue;
    const double* row = matrix.data() + a * m;
    for (std::size_t j = 0; j < m; ++j) {
      const double v = base + row[j];
      if (v < pre.value[j]) {
        pre.value[j] = v;
        pre.from[j] = static_cast<int>(a);
      }
    }
  }
}

bool any_reached(const Layer& layer) {
  return std::any_of(layer.value.begin(), layer.value.end(), [](double v) { return v < kNoPath; });
}

}  // namespace

std::optional<Transition> best_transition(const PlanningCell& cell, const CellConfig& from,
                                          const CellConfig& to, std::vector<Transition>& scratch) {
  enumerate_transitions(cell, from, to, scratch);
  return cheapest(scratch);
}

ManipulationPlan plan_shell(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves,
                            std::string strategy, bool& complete) {
  ManipulationPlan plan;
  plan.strategy = std::move(strategy);
  plan.moves = moves;
  complete = true;
  if (moves.empty()) {
    plan.feasible = true;
    return plan;
  }
  for (const auto& m : moves)
    if (cell.turn_ready(m.face).empty()) {
      plan.reason = cell.why_not_turnable(m.face);
      return plan;
    }
  complete = false;
  return plan;
}

ManipulationPlan plan_optimal(const PlanningCell& cell, const std::vector<cube::FaceTurn>& moves) {
  return plan_optimal(cell.graph(), moves);
}

ManipulationPlan plan_optimal(const TurnGraph& graph, const std::vector<cube::FaceTurn>& moves) {
  const PlanningCell& cell = graph.cell();
  bool complete = false;
  ManipulationPlan plan = plan_shell(cell, moves, "optimal", complete);
  if (complete) return plan;

  const std::size_t n = moves.size();
  std::vector<Layer> pre(n);
  std::vector<Layer> post(n);
  const auto& first = graph.initial(moves[0].face);
  pre[0].reset(first.size());
  pre[0].value = first;
  for (std::size_t k = 0; k < n; ++k) {
    relax_turns(graph, moves[k], pre[k], post[k]);
    if (!any_reached(post[k])) {
      plan.reason = k == 0 ? std::string(
                                 "the cube cannot be taken from its start placement into a "
                                 "configuration that can make the first turn (") +
                                 cube::face_letter(moves[0].face) + ") within the wrist limits"
                           : "no feasible way to make turn " + std::to_string(k + 1) + " (" +
                                 cube::face_letter(moves[k].face) + ") within the wrist limits";
      return plan;
    }
    if (k + 1 == n) break;
    relax_transitions(graph, moves[k].face, moves[k + 1].face, post[k], pre[k + 1]);
    if (!any_reached(pre[k + 1])) {
      plan.reason = "no feasible transition leads from turn " + std::to_string(k + 1) +
                    " to a configuration that turns " + cube::face_letter(moves[k + 1].face);
      return plan;
    }
  }

  // The cheapest end with its final release (which puts the cube back at home from the other
  // sites), then back along the pointers; the transitions themselves are rebuilt for the chosen
  // pairs only.
  const auto& last = post[n - 1].value;
  const auto& ends = graph.nodes(moves[n - 1].face);
  int at = -1;
  double best_end = kNoPath;
  std::optional<Transition> release;
  for (std::size_t a = 0; a < last.size(); ++a) {
    if (last[a] == kNoPath) continue;
    auto r = final_release(cell, ends[a]);
    if (r && last[a] + r->cost_s < best_end) {
      best_end = last[a] + r->cost_s;
      at = static_cast<int>(a);
      release = r;
    }
  }
  if (at < 0) {
    plan.reason = "no arm can put the cube back at home after the last turn";
    return plan;
  }
  plan.turns.resize(n);
  plan.between.resize(n - 1);
  std::vector<Transition> scratch;
  for (std::size_t k = n; k-- > 0;) {
    const auto a = static_cast<std::size_t>(at);
    const int i = post[k].from[a];
    const auto& nodes = graph.nodes(moves[k].face);
    const auto& edge = graph.turns(moves[k].face, i, moves[k].quarter_turns)
                           .at(static_cast<std::size_t>(post[k].edge[a]));
    plan.turns[k] = {moves[k], nodes[static_cast<std::size_t>(i)], edge.option};
    const int before = pre[k].from[static_cast<std::size_t>(i)];
    if (k == 0) {
      enumerate_initial(cell, plan.turns[0].before, scratch);
      plan.initial = *cheapest(scratch);
    } else {
      const CellConfig& from = graph.nodes(moves[k - 1].face)[static_cast<std::size_t>(before)];
      plan.between[k - 1] = *best_transition(cell, from, plan.turns[k].before, scratch);
    }
    at = before;
  }
  plan.release = *release;
  plan.feasible = true;
  total_time(plan);
  return plan;
}

}  // namespace bimanip::task
