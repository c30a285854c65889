#pragma once
// What the optimal planner searches, precomputed once per cell because none of it depends on the
// turn sequence: for each face the configurations ready to turn it (the nodes), the ways each
// node can make a turn (edges to the nodes the turn leaves) and the cheapest transition cost from
// every node of one face to every node of another (a matrix per face pair, built when first
// needed). Planning one sequence is then a dynamic program over small dense vectors.

#include <array>
#include <limits>
#include <unordered_map>
#include <vector>

#include "bimanip/task/turn_option.hpp"

namespace bimanip::task {

inline constexpr double kNoPath = std::numeric_limits<double>::infinity();

struct TurnEdge {
  int to = -1;  // node of the same face after the turn
  TurnOption option;
};

class TurnGraph {
 public:
  // Keeps a reference to `cell`; cheap: the tables are filled on first use (not thread-safe).
  explicit TurnGraph(const PlanningCell& cell);

  [[nodiscard]] const PlanningCell& cell() const { return cell_; }
  [[nodiscard]] const std::vector<CellConfig>& nodes(cube::Face face) const {
    return cell_.turn_ready(face);
  }
  // Every way node i of `face` can turn it by `quarter_turns` (1, 2, 3).
  [[nodiscard]] const std::vector<TurnEdge>& turns(cube::Face face, int i, int quarter_turns) const;
  // Cost of the cheapest first grasps into each node of `face` (kNoPath if none).
  [[nodiscard]] const std::vector<double>& initial(cube::Face face) const;
  // Row-major nodes(from) x nodes(to): cheapest_transition_cost between them (kNoPath if none).
  [[nodiscard]] const std::vector<double>& transitions(cube::Face from, cube::Face to) const;
  // Fills every table now (what a first plan would otherwise pay for).
  void precompute() const;

 private:
  [[nodiscard]] int node_of(cube::Face face, const CellConfig& c) const;

  const PlanningCell& cell_;
  std::array<std::unordered_map<std::uint64_t, int>, 6> index_;
  mutable std::array<std::vector<std::array<std::vector<TurnEdge>, 3>>, 6> turns_;
  mutable std::array<bool, 6> turns_known_{};
  mutable std::array<std::vector<double>, 6> initial_;
  mutable std::array<std::vector<double>, 36> transitions_;
};

}  // namespace bimanip::task
