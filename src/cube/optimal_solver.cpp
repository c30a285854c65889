#include "bimanip/cube/optimal_solver.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "bimanip/cube/coordinates.hpp"
#include "bimanip/cube/optimal_table.hpp"
#include "bimanip/cube/phase1_table.hpp"
#include "bimanip/cube/search_budget.hpp"
#include "bimanip/cube/solver_tables.hpp"
#include "bimanip/cube/symmetry.hpp"
#include "bimanip/cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

constexpr int kMaxDepth = 31;

struct State {
  std::array<std::uint16_t, kAxes> twist, flip, slice;  // of the cube rotated to each axis
  std::array<std::uint8_t, kAxes> extra;                // the table's extra coordinate, per axis
  std::array<std::uint8_t, kAxes> dist;                 // exact table distance along each axis
  std::uint16_t corner_perm;
};

class Ida {
 public:
  Ida(const SolverTables& t, const Refinement& r, const Mod3Table& table, const CubieCube& cube,
      SearchBudget& budget)
      : t_(t), r_(r), table_(table), cube_(cube), budget_(budget) {
    for (int k = 0; k < kAxes; ++k) {
      for (int m = 0; m < kMoves; ++m)
        axis_move_[k][m] = static_cast<std::uint8_t>(rotate_axis_move(k, m));
    }
  }

  [[nodiscard]] State state_of(const CubieCube& cube) const {
    State s{};
    for (int k = 0; k < kAxes; ++k) {
      const CubieCube r = rotate_axis(cube, k);
      s.twist[k] = static_cast<std::uint16_t>(twist(r));
      s.flip[k] = static_cast<std::uint16_t>(flip(r));
      s.slice[k] = static_cast<std::uint16_t>(slice(r));
      s.extra[k] = static_cast<std::uint8_t>(r_.coordinate(r));
      s.dist[k] = static_cast<std::uint8_t>(
          refined_distance(t_, r_, table_, s.twist[k], s.flip[k], s.slice[k], s.extra[k]));
    }
    s.corner_perm = static_cast<std::uint16_t>(corner_perm(cube));
    return s;
  }

  [[nodiscard]] int corner_bound(const State& s) const {
    const std::uint32_t cc = t_.corner_perm_classes.raw_to_class[s.corner_perm];
    return t_.corners[(cc >> 4) * kTwists + t_.twist_conj[s.twist[0] * kSyms + (cc & 15U)]];
  }
  [[nodiscard]] int bound(const State& s) const {
    return std::max({corner_bound(s), int{s.dist[0]}, int{s.dist[1]}, int{s.dist[2]}});
  }

  // Depth-first search for a solution of exactly `togo` more moves.
  bool search(const State& s, int depth, int togo, int last_face) {
    if (togo == 0) return solved_by_path(depth);
    // All children's table entries (random reads in 35 MB or 2.5 GB, three per child) are
    // prefetched before any is used, so the memory latencies overlap.
    std::array<Child, kMoves> children;
    int n = 0;
    for (int m = 0; m < kMoves; ++m) {
      if (!allowed_after(move_face(m), last_face)) continue;
      Child& c = children[n++];
      c.move = m;
      for (int k = 0; k < kAxes; ++k) {
        const int mk = axis_move_[k][m];
        c.state.twist[k] = t_.twist_move[s.twist[k] * kMoves + mk];
        c.state.flip[k] = t_.flip_move[s.flip[k] * kMoves + mk];
        c.state.slice[k] = t_.slice_move[s.slice[k] * kMoves + mk];
        c.state.extra[k] = static_cast<std::uint8_t>(r_.move[s.extra[k] * kMoves + mk]);
        c.index[k] = refined_index(t_, r_, c.state.twist[k], c.state.flip[k], c.state.slice[k],
                                   c.state.extra[k]);
        __builtin_prefetch(&table_.words[c.index[k] >> 5]);
      }
      c.state.corner_perm = t_.corner_perm_move[s.corner_perm * kMoves + m];
    }
    for (int i = 0; i < n; ++i) {
      if (budget_.tick()) return false;
      Child& c = children[i];
      if (corner_bound(c.state) >= togo || !table_below(s, c, togo)) continue;
      path_[depth] = static_cast<std::uint8_t>(c.move);
      if (search(c.state, depth + 1, togo - 1, move_face(c.move))) return true;
      if (budget_.exhausted()) return false;
    }
    return false;
  }

  std::vector<FaceTurn> path(int length) const {
    std::vector<FaceTurn> turns;
    for (int i = 0; i < length; ++i) turns.push_back(move_turn(path_[i]));
    return turns;
  }

 private:
  struct Child {
    State state;
    std::array<std::size_t, kAxes> index;  // in the table, per axis
    int move;
  };

  // Sets the child's exact table distances from its parent's; false as soon as one axis
  // needs `togo` moves or more.
  bool table_below(const State& parent, Child& c, int togo) const {
    for (int k = 0; k < kAxes; ++k) {
      const int d = next_distance(parent.dist[k], table_.get(c.index[k]));
      if (d >= togo) return false;
      c.state.dist[k] = static_cast<std::uint8_t>(d);
    }
    return true;
  }

  // The heuristic at 0 leaves edges permuted inside their slices possible: check the cubies.
  bool solved_by_path(int length) const {
    CubieCube c = cube_;
    for (int i = 0; i < length; ++i) c *= move_cube(path_[i]);
    return c.is_solved();
  }

  const SolverTables& t_;
  const Refinement& r_;
  const Mod3Table& table_;
  const CubieCube& cube_;
  SearchBudget& budget_;
  std::array<std::array<std::uint8_t, kMoves>, kAxes> axis_move_{};
  std::array<std::uint8_t, kMaxDepth> path_{};
};

}  // namespace

OptimalSolver::OptimalSolver() : OptimalSolver(solver_tables()) {}
OptimalSolver::OptimalSolver(const SolverTables& tables, const OptimalTable* large)
    : t_(tables), large_(large), trivial_(std::make_unique<Refinement>(trivial_refinement())) {}
OptimalSolver::~OptimalSolver() = default;

int OptimalSolver::lower_bound(const CubieCube& cube, OptimalTableUse use) const {
  const OptimalTable* large = large_ != nullptr ? large_ : optimal_table(use);
  SearchBudget unused(1);
  const Ida ida(t_, large != nullptr ? large->refinement : *trivial_,
                large != nullptr ? large->table : t_.phase1, cube, unused);
  return ida.bound(ida.state_of(cube));
}

Solution OptimalSolver::solve(const CubieCube& cube, const SolveOptions& options) {
  if (options.max_length < 0 || options.max_length > kMaxDepth)
    throw SolveError("max length out of range");
  const OptimalTable* large = large_ != nullptr ? large_ : optimal_table(options.optimal_table);
  SearchBudget budget(options.time_limit_ms, options.budget_clock);
  Ida ida(t_, large != nullptr ? large->refinement : *trivial_,
          large != nullptr ? large->table : t_.phase1, cube, budget);
  const State start = ida.state_of(cube);
  for (int depth = ida.bound(start); depth <= options.max_length; ++depth) {
    if (ida.search(start, 0, depth, -1)) {
      Solution s;
      s.turns = ida.path(depth);
      if (!solves(cube, s.turns))
        throw std::logic_error("optimal solver: internal error, solution does not solve");
      s.optimal_proven = true;
      s.nodes = budget.nodes();
      s.elapsed_ms = budget.elapsed_ms();
      return s;
    }
    if (budget.exhausted()) {
      throw SolveError("optimal search reached the time limit of " +
                       std::to_string(options.time_limit_ms) + " ms: no solution shorter than " +
                       std::to_string(depth) + " moves exists, depth " + std::to_string(depth) +
                       " not finished");
    }
  }
  throw SolveError("no solution of at most " + std::to_string(options.max_length) +
                   " moves exists");
}

}  // namespace bimanip::cube
