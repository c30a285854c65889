#include "bimanip/cube/two_phase_solver.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "bimanip/cube/optimal_solver.hpp"
#include "cube/coordinates.hpp"
#include "cube/phase1_table.hpp"
#include "cube/search_budget.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {

bool solves(const CubieCube& cube, const std::vector<FaceTurn>& turns) {
  CubieCube c = cube;
  for (FaceTurn t : turns) apply(c, t);
  return c.is_solved();
}

namespace {
constexpr int kMaxDepth = 31;
constexpr int kStarts = 2 * kAxes;  // three axes, each on the cube and on its inverse
}  // namespace

// One search at a time; all buffers preallocated, nothing allocated in the recursion.
class TwoPhaseSolver::Search {
 public:
  explicit Search(const SolverTables& t) : t_(t) {
    for (int k = 0; k < kAxes; ++k) {
      for (int m = 0; m < kMoves; ++m)
        unrotate_[k][rotate_axis_move(k, m)] = static_cast<std::uint8_t>(m);
    }
  }

  // Runs the search; solutions go to found (all within the window in `collect` mode, else
  // each one shorter than the last). Returns true if the search space was exhausted.
  bool run(const CubieCube& cube, int max_length, int target_length, int collect_extra,
           int collect_count, SearchBudget& budget) {
    budget_ = &budget;
    found.clear();
    collect_extra_ = collect_extra;
    collect_count_ = collect_count;
    limit_ = max_length;
    target_ = target_length;
    stop_ = false;
    prepare_starts(cube);
    for (int length1 = 0; length1 <= limit_ && !stop_; ++length1) {
      for (int o = 0; o < kStarts && !stop_; ++o) {
        const Start& s = starts_[o];
        if (s.duplicate || s.distance > length1) continue;
        start_ = o;
        cubes_[0] = s.cube;
        valid_ = 0;
        phase1(s.twist, s.flip, s.slice, s.distance, 0, length1, -1);
      }
    }
    return !budget.exhausted() && !stop_;
  }

  struct Found {
    std::vector<FaceTurn> turns;
  };
  std::vector<Found> found;

  // Collecting: keeps the `collect_count_` shortest distinct solutions (ties in the order found);
  // with that many in hand only strictly shorter ones can still enter.
  void keep_best() {
    std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
      return a.turns.size() < b.turns.size();
    });
    std::vector<Found> kept;
    for (Found& f : found) {
      if (kept.size() == static_cast<std::size_t>(collect_count_)) break;
      const bool seen =
          std::any_of(kept.begin(), kept.end(), [&](const Found& k) { return k.turns == f.turns; });
      if (!seen) kept.push_back(std::move(f));
    }
    found = std::move(kept);
    if (found.size() == static_cast<std::size_t>(collect_count_))
      limit_ = std::min(limit_, static_cast<int>(found.back().turns.size()) - 1);
  }

 private:
  struct Start {
    CubieCube cube;
    int twist = 0, flip = 0, slice = 0;
    int distance = 0;  // exact phase-1 distance
    bool inverse = false, duplicate = false;
    int axis = 0;
  };

  void prepare_starts(const CubieCube& cube) {
    const CubieCube inv = cube.inverse();
    for (int o = 0; o < kStarts; ++o) {
      Start& s = starts_[o];
      s.axis = o / 2;
      s.inverse = o % 2 == 1;
      s.cube = rotate_axis(s.inverse ? inv : cube, s.axis);
      s.twist = twist(s.cube);
      s.flip = flip(s.cube);
      s.slice = slice(s.cube);
      s.distance = phase1_distance(t_, s.twist, s.flip, s.slice);
      s.duplicate = false;
      for (int p = 0; p < o; ++p) s.duplicate = s.duplicate || starts_[p].cube == s.cube;
    }
  }

  struct Child {
    int move, tw, fl, sl;
    std::size_t index;  // in the phase-1 table
  };

  // Phase-2 state: corner and UD-edge permutations, slice permutation, and the two combinations.
  struct P2 {
    int cp, ep, mp, cc, ec;
  };

  [[nodiscard]] int phase2_bound(const P2& s) const {
    constexpr int kPair = kCombs * kSlicePerms;
    const std::uint32_t c = t_.corner_perm_classes.raw_to_class[s.cp];
    const std::uint32_t e = t_.ud_edge_perm_classes.raw_to_class[s.ep];
    const unsigned cs = c & 15U;
    const unsigned es = e & 15U;
    const int a = t_.corner_edge_comb[(c >> 4) * kPair +
                                      t_.ud_edge_comb_conj[s.ec * kSyms + cs] * kSlicePerms +
                                      t_.slice_perm_conj[s.mp * kSyms + cs]];
    const int b = t_.edge_corner_comb[(e >> 4) * kPair +
                                      t_.corner_comb_conj[s.cc * kSyms + es] * kSlicePerms +
                                      t_.slice_perm_conj[s.mp * kSyms + es]];
    return std::max(a, b);
  }

  // Every phase-1 sequence of exactly `togo` more moves that ends in the subgroup with a move
  // outside it (otherwise a shorter phase 1 would do), then phase 2 on each. `dist` is the exact
  // distance of (tw, fl, sl) to the subgroup.
  void phase1(int tw, int fl, int sl, int dist, int depth, int togo, int last_face) {
    if (togo == 0) {
      phase2_start(depth);
      return;
    }
    if (togo == 1) return phase1_last(tw, fl, sl, depth, last_face);
    // First every child's table entry (prefetched: they are random reads in 35 MB), then the
    // children in order, so the memory latencies overlap.
    std::array<Child, kMoves> children;
    int n = 0;
    for (int m = 0; m < kMoves; ++m) {
      if (!allowed_after(move_face(m), last_face)) continue;
      Child& c = children[n++];
      c.move = m;
      c.tw = t_.twist_move[tw * kMoves + m];
      c.fl = t_.flip_move[fl * kMoves + m];
      c.sl = t_.slice_move[sl * kMoves + m];
      c.index = phase1_index(t_, c.tw, c.fl, c.sl);
      __builtin_prefetch(&t_.phase1.words[c.index >> 5]);
    }
    for (int i = 0; i < n; ++i) {
      const Child& c = children[i];
      if (budget_->tick()) return void(stop_ = true);
      const int dist2 = next_distance(dist, t_.phase1.get(c.index));
      if (dist2 >= togo) continue;
      path1_[depth] = static_cast<std::uint8_t>(c.move);
      valid_ = std::min(valid_, depth);
      phase1(c.tw, c.fl, c.sl, dist2, depth + 1, togo - 1, move_face(c.move));
      if (stop_) return;
    }
  }

  // The last phase-1 move must reach the subgroup (all three coordinates 0: no table needed)
  // with a move outside it.
  void phase1_last(int tw, int fl, int sl, int depth, int last_face) {
    for (int m = 0; m < kMoves; ++m) {
      if (!allowed_after(move_face(m), last_face) || is_phase2_move(m)) continue;
      if (budget_->tick()) return void(stop_ = true);
      if (t_.twist_move[tw * kMoves + m] != 0 || t_.flip_move[fl * kMoves + m] != 0 ||
          t_.slice_move[sl * kMoves + m] != 0)
        continue;
      path1_[depth] = static_cast<std::uint8_t>(m);
      valid_ = std::min(valid_, depth);
      phase2_start(depth + 1);
      if (stop_) return;
    }
  }

  void phase2_start(int length1) {
    const int max2 = limit_ - length1;
    if (max2 < 0) return;
    for (int i = valid_; i < length1; ++i) cubes_[i + 1] = cubes_[i] * move_cube(path1_[i]);
    valid_ = length1;
    const CubieCube& c = cubes_[length1];
    const P2 p2{corner_perm(c), ud_edge_perm(c), slice_perm(c), corner_comb(c), ud_edge_comb(c)};
    const int bound = phase2_bound(p2);
    const int last_face = length1 > 0 ? move_face(path1_[length1 - 1]) : -1;
    length1_ = length1;
    // The bound on length2 tightens as solutions are found (limit_ shrinks).
    for (int length2 = bound; length1 + length2 <= limit_ && !stop_; ++length2) {
      if (phase2(p2, 0, length2, last_face)) return;
    }
  }

  // Phase-2 sequences of exactly `togo` more moves to solved. Collecting, it records each one
  // and goes on; otherwise it records the first and returns true.
  bool phase2(const P2& s, int depth, int togo, int last_face) {
    if (togo == 0) {  // a bound of 0 from both tables means solved
      record(length1_, depth);
      return collect_extra_ < 0;
    }
    for (int i = 0; i < kPhase2Moves; ++i) {
      const int m = kPhase2MoveList[i];
      const int face = move_face(m);
      if (!allowed_after(face, last_face)) continue;
      if (budget_->tick()) return stop_ = true, false;
      const P2 n{
          t_.corner_perm_move[s.cp * kMoves + m], t_.ud_edge_perm_move[s.ep * kPhase2Moves + i],
          t_.slice_perm_move[s.mp * kPhase2Moves + i], t_.corner_comb_move[s.cc * kPhase2Moves + i],
          t_.ud_edge_comb_move[s.ec * kPhase2Moves + i]};
      if (phase2_bound(n) >= togo) continue;
      path2_[depth] = static_cast<std::uint8_t>(m);
      if (phase2(n, depth + 1, togo - 1, face)) return true;
      if (stop_) return false;
    }
    return false;
  }

  // Maps the found sequence back to the original cube's frame and keeps it.
  void record(int length1, int length2) {
    const Start& s = starts_[start_];
    std::array<int, 2 * kMaxDepth> moves{};
    const int n = length1 + length2;
    for (int i = 0; i < length1; ++i) moves[i] = unrotate_[s.axis][path1_[i]];
    for (int i = 0; i < length2; ++i) moves[length1 + i] = unrotate_[s.axis][path2_[i]];
    Found f;
    f.turns.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      // The inverse's solution m1..mn solves the cube as mn^-1 ... m1^-1.
      const int m = s.inverse ? inverse_move(moves[n - 1 - i]) : moves[i];
      f.turns.push_back(move_turn(m));
    }
    found.push_back(std::move(f));
    if (collect_extra_ < 0) {
      limit_ = n - 1;  // from now on only shorter ones
      if (n <= target_) stop_ = true;
    } else {
      limit_ = std::min(limit_, n + collect_extra_);
      if (found.size() >= 2 * static_cast<std::size_t>(collect_count_)) keep_best();
    }
  }

  const SolverTables& t_;
  std::array<std::array<std::uint8_t, kMoves>, kAxes> unrotate_{};
  std::array<Start, kStarts> starts_{};
  std::array<CubieCube, kMaxDepth + 1> cubes_{};  // cubes_[i]: the start after path1_[0..i)
  std::array<std::uint8_t, kMaxDepth> path1_{};
  std::array<std::uint8_t, kMaxDepth> path2_{};
  SearchBudget* budget_ = nullptr;
  int valid_ = 0;  // cubes_[0..valid_] match the current path1_
  int start_ = 0;
  int limit_ = 0;  // longest total length still wanted
  int target_ = 0;
  int collect_extra_ = -1;  // collecting: solutions up to this many moves over the shortest
  int collect_count_ = 1;   // collecting: how many solutions are wanted
  int length1_ = 0;         // length of the phase-1 sequence phase 2 is completing
  bool stop_ = false;
};

TwoPhaseSolver::TwoPhaseSolver() : TwoPhaseSolver(solver_tables()) {}
TwoPhaseSolver::TwoPhaseSolver(const SolverTables& tables)
    : tables_(tables), search_(std::make_unique<Search>(tables)) {}
TwoPhaseSolver::~TwoPhaseSolver() = default;

namespace {
void check_request(int max_length, double time_limit_ms) {
  if (max_length < 0 || max_length > kMaxDepth) {
    throw SolveError("max length must be in 0.." + std::to_string(kMaxDepth) + ", got " +
                     std::to_string(max_length));
  }
  if (!(time_limit_ms > 0)) throw SolveError("time limit must be positive");
}

Solution verified(const CubieCube& cube, std::vector<FaceTurn> turns, const SearchBudget& budget,
                  bool proven) {
  if (!solves(cube, turns))
    throw std::logic_error("two-phase solver: internal error, solution does not solve");
  Solution s;
  s.turns = std::move(turns);
  s.optimal_proven = proven;
  s.stopped_on_budget = budget.exhausted();
  s.nodes = budget.nodes();
  s.elapsed_ms = budget.elapsed_ms();
  return s;
}

[[noreturn]] void no_solution(int max_length, const SearchBudget& budget) {
  if (budget.exhausted()) {
    throw SolveError("no solution of at most " + std::to_string(max_length) +
                     " moves found within the budget (time or search nodes)");
  }
  throw SolveError("no solution of at most " + std::to_string(max_length) + " moves exists");
}
}  // namespace

Solution TwoPhaseSolver::solve(const CubieCube& cube, const SolveOptions& options) {
  check_request(options.max_length, options.time_limit_ms);
  if (options.optimal) return OptimalSolver(tables_).solve(cube, options);
  SearchBudget budget(options.time_limit_ms, options.budget_clock, options.max_nodes);
  const bool exhausted =
      search_->run(cube, options.max_length, options.target_length, -1, 1, budget);
  if (search_->found.empty()) no_solution(options.max_length, budget);
  return verified(cube, std::move(search_->found.back().turns), budget, exhausted);
}

std::vector<Solution> TwoPhaseSolver::alternatives(const CubieCube& cube, int count,
                                                   int max_extra_moves, double time_limit_ms,
                                                   int max_length, long long max_nodes) {
  check_request(max_length, time_limit_ms);
  if (count < 1 || max_extra_moves < 0)
    throw SolveError("alternatives: count must be >= 1 and extra moves >= 0");
  SearchBudget budget(time_limit_ms, BudgetClock::Wall, max_nodes);
  const bool exhausted = search_->run(cube, max_length, 0, max_extra_moves, count, budget);
  auto& found = search_->found;
  if (found.empty()) no_solution(max_length, budget);
  search_->keep_best();
  const std::size_t window = found.front().turns.size() + static_cast<std::size_t>(max_extra_moves);
  std::vector<Solution> out;
  for (auto& f : found) {
    if (f.turns.size() > window) break;
    out.push_back(verified(cube, std::move(f.turns), budget, exhausted && out.empty()));
  }
  return out;
}

}  // namespace bimanip::cube
