#include "bimanip/task/manipulation_planner.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace bimanip::task {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PreNode {
  double value = kInf;
  int from_post = -1;  // index in the previous post layer (-1: from the start)
  Transition via;
};

struct PostNode {
  CellConfig config;
  double value = kInf;
  int from_pre = -1;
  TurnOption option;
};

std::optional<Transition> cheapest(const std::vector<Transition>& options) {
  std::optional<Transition> best;
  for (const auto& t : options)
    if (!best || t.cost_s < best->cost_s) best = t;
  return best;
}

std::uint64_t key(const CellConfig& c, int states) {
  return (static_cast<std::uint64_t>(c.placement) * static_cast<std::uint64_t>(states) +
          static_cast<std::uint64_t>(c.state[0])) *
             static_cast<std::uint64_t>(states) +
         static_cast<std::uint64_t>(c.state[1]);
}

// Best predecessor of every configuration in `next`. Exact, but skips pairs that cannot win:
// posts are visited cheapest first, and a change of placement costs at least a release, a
// retract, an approach and a grasp.
void relax_transitions(const PlanningCell& cell, const std::vector<PostNode>& posts,
                       const std::vector<CellConfig>& next, std::vector<PreNode>& out,
                       std::vector<Transition>& scratch) {
  std::vector<std::size_t> order(posts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return posts[a].value < posts[b].value; });
  const auto& t = cell.motion().times();
  const double move_bound = t.gripper_open_s + t.retract_s + t.approach_s + t.gripper_close_s;
  std::unordered_map<int, std::vector<std::size_t>> by_placement;
  for (std::size_t p : order) by_placement[posts[p].config.placement].push_back(p);
  auto relax = [&](PreNode& best, const CellConfig& to, std::size_t p) {
    const PostNode& from = posts[p];
    if (from.value + cheapest_transition_cost(cell, from.config, to) >= best.value) return;
    enumerate_transitions(cell, from.config, to, scratch);
    for (const auto& tr : scratch)
      if (from.value + tr.cost_s < best.value)
        best = {from.value + tr.cost_s, static_cast<int>(p), tr};
  };
  for (std::size_t j = 0; j < next.size(); ++j) {
    PreNode& best = out[j];
    // Same placement first (cheap transitions set a tight bound), then the transfers, cheapest
    // first, until not even the fixed part of a transfer could improve.
    if (auto it = by_placement.find(next[j].placement); it != by_placement.end())
      for (std::size_t p : it->second) {
        if (posts[p].value >= best.value) break;
        relax(best, next[j], p);
      }
    for (std::size_t p : order) {
      if (posts[p].value + move_bound >= best.value) break;
      if (posts[p].config.placement != next[j].placement) relax(best, next[j], p);
    }
  }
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
  bool complete = false;
  ManipulationPlan plan = plan_shell(cell, moves, "optimal", complete);
  if (complete) return plan;

  const std::size_t n = moves.size();
  std::vector<std::vector<PreNode>> pre(n);
  std::vector<std::vector<PostNode>> post(n);
  std::vector<Transition> scratch;
  std::vector<TurnOption> turns;

  const auto& first = cell.turn_ready(moves[0].face);
  pre[0].resize(first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    enumerate_initial(cell, first[i], scratch);
    if (auto t = cheapest(scratch)) pre[0][i] = {t->cost_s, -1, *t};
  }

  for (std::size_t k = 0; k < n; ++k) {
    const auto& ready = cell.turn_ready(moves[k].face);
    std::unordered_map<std::uint64_t, int> index;
    for (std::size_t i = 0; i < ready.size(); ++i) {
      if (pre[k][i].value == kInf) continue;
      enumerate_turns(cell, ready[i], moves[k], turns);
      for (const auto& opt : turns) {
        const double v = pre[k][i].value + opt.cost_s;
        auto [it, fresh] =
            index.try_emplace(key(opt.after, cell.state_count()), static_cast<int>(post[k].size()));
        if (fresh) post[k].push_back({opt.after, kInf, -1, {}});
        PostNode& node = post[k][static_cast<std::size_t>(it->second)];
        if (v < node.value) node = {opt.after, v, static_cast<int>(i), opt};
      }
    }
    if (post[k].empty()) {
      plan.reason = k == 0 ? std::string(
                                 "the cube cannot be taken from its start placement into a "
                                 "configuration that can make the first turn (") +
                                 cube::face_letter(moves[0].face) + ") within the wrist limits"
                           : "no feasible way to make turn " + std::to_string(k + 1) + " (" +
                                 cube::face_letter(moves[k].face) + ") within the wrist limits";
      return plan;
    }
    if (k + 1 == n) break;
    const auto& next = cell.turn_ready(moves[k + 1].face);
    pre[k + 1].resize(next.size());
    relax_transitions(cell, post[k], next, pre[k + 1], scratch);
    bool reached = false;
    for (const auto& node : pre[k + 1]) reached = reached || node.value < kInf;
    if (!reached) {
      plan.reason = "no feasible transition leads from turn " + std::to_string(k + 1) +
                    " to a configuration that turns " + cube::face_letter(moves[k + 1].face);
      return plan;
    }
  }

  // The cheapest end, then back along the pointers.
  int at = -1;
  for (std::size_t p = 0; p < post[n - 1].size(); ++p)
    if (at < 0 || post[n - 1][p].value < post[n - 1][static_cast<std::size_t>(at)].value)
      at = static_cast<int>(p);
  if (post[n - 1][static_cast<std::size_t>(at)].value == kInf) {
    plan.reason = "no feasible sequence of grasps connects the turns";
    return plan;
  }
  plan.turns.resize(n);
  plan.between.resize(n - 1);
  for (std::size_t k = n; k-- > 0;) {
    const PostNode& node = post[k][static_cast<std::size_t>(at)];
    const PreNode& before = pre[k][static_cast<std::size_t>(node.from_pre)];
    plan.turns[k] = {moves[k],
                     cell.turn_ready(moves[k].face)[static_cast<std::size_t>(node.from_pre)],
                     node.option};
    if (k == 0)
      plan.initial = before.via;
    else
      plan.between[k - 1] = before.via;
    at = before.from_post;
  }
  plan.release = final_release(cell, plan.turns.back().option.after);
  plan.feasible = true;
  total_time(plan);
  return plan;
}

}  // namespace bimanip::task
