#include "bimanip/task/turn_graph.hpp"

#include <algorithm>

#include "bimanip/task/transition.hpp"

namespace bimanip::task {
namespace {

std::uint64_t config_key(const CellConfig& c) {
  return (static_cast<std::uint64_t>(c.placement) << 40) |
         (static_cast<std::uint64_t>(c.state[Arm::A1]) << 20) |
         static_cast<std::uint64_t>(c.state[Arm::A2]);
}

std::size_t face_index(cube::Face f) { return static_cast<std::size_t>(f); }

}  // namespace

TurnGraph::TurnGraph(const PlanningCell& cell) : cell_(cell) {
  for (int f = 0; f < cube::kFaces; ++f) {
    const auto& nodes = cell_.turn_ready(static_cast<cube::Face>(f));
    auto& index = index_[static_cast<std::size_t>(f)];
    for (std::size_t i = 0; i < nodes.size(); ++i)
      index.emplace(config_key(nodes[i]), static_cast<int>(i));
  }
}

int TurnGraph::node_of(cube::Face face, const CellConfig& c) const {
  const auto& index = index_[face_index(face)];
  const auto it = index.find(config_key(c));
  return it == index.end() ? -1 : it->second;
}

const std::vector<TurnEdge>& TurnGraph::turns(cube::Face face, int i, int quarter_turns) const {
  const std::size_t f = face_index(face);
  if (!turns_known_[f]) {
    const auto& nodes = this->nodes(face);
    turns_[f].resize(nodes.size());
    std::vector<TurnOption> options;
    for (std::size_t n = 0; n < nodes.size(); ++n)
      for (int q = 1; q <= 3; ++q) {
        enumerate_turns(cell_, nodes[n], {face, static_cast<std::uint8_t>(q)}, options);
        for (const auto& opt : options) {
          // A turn always leaves a configuration ready for the same face (same site, both
          // grasps on its axis); one the table lacks would be a bug in the cell.
          const int to = node_of(face, opt.after);
          if (to >= 0) turns_[f][n][static_cast<std::size_t>(q - 1)].push_back({to, opt});
        }
      }
    turns_known_[f] = true;
  }
  return turns_[f].at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(quarter_turns - 1));
}

const std::vector<double>& TurnGraph::initial(cube::Face face) const {
  auto& out = initial_[face_index(face)];
  if (out.empty() && !nodes(face).empty()) {
    std::vector<Transition> scratch;
    for (const auto& c : nodes(face)) {
      enumerate_initial(cell_, c, scratch);
      double best = kNoPath;
      for (const auto& t : scratch) best = std::min(best, t.cost_s);
      out.push_back(best);
    }
  }
  return out;
}

const std::vector<double>& TurnGraph::transitions(cube::Face from, cube::Face to) const {
  auto& out = transitions_[face_index(from) * 6 + face_index(to)];
  const auto& a = nodes(from);
  const auto& b = nodes(to);
  if (out.empty() && !a.empty() && !b.empty()) {
    out.resize(a.size() * b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        out[i * b.size() + j] = cheapest_transition_cost(cell_, a[i], b[j]);
  }
  return out;
}

void TurnGraph::precompute() const {
  for (int f = 0; f < cube::kFaces; ++f) {
    const auto face = static_cast<cube::Face>(f);
    if (nodes(face).empty()) continue;
    (void)turns(face, 0, 1);
    (void)initial(face);
    for (int g = 0; g < cube::kFaces; ++g) (void)transitions(face, static_cast<cube::Face>(g));
  }
}

}  // namespace bimanip::task
