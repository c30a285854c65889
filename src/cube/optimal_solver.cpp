#include "bimanip/cube/optimal_solver.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "cube/axis_view.hpp"
#include "cube/coordinates.hpp"
#include "cube/optimal_table.hpp"
#include "cube/phase1_table.hpp"
#include "cube/search_budget.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

constexpr int kMaxDepth = 31;

// One end of the search: a cube's table coordinates along the three axes and its exact table
// distances there. With an exact table the search keeps two ends, the position and its inverse,
// and extends either (Rokicki's nxopt): a move m appended to the inverse is m^-1 put in front of
// the position, and the solution is the position's moves followed by the inverse's, reversed
// and inverted.
struct End {
  std::array<std::uint16_t, kAxes> twist, flip, slice;
  std::array<std::uint8_t, kAxes> extra;  // the table's extra coordinate
  std::array<std::uint8_t, kAxes> dist;
  std::uint16_t corner_perm;
  CubieCube cube;  // kept only with an exact table (the other end premultiplies it)
};

struct State {
  std::array<End, 2> end;  // the position and (exact table only) its inverse
};

// A node of the search tree at the depth where the threads split the work, with its path.
struct FrontierNode {
  State state;
  std::array<std::uint8_t, kMaxDepth> path;
  std::array<int, 2> last_face;
};

// The table's entries along the three axes are coset distances for a subgroup holding the
// axis' two face turns (they change none of its coordinates). So an entry of x along axis k also
// says that no solution of x moves ends with a turn of axis k (drop it: x - 1 would do): all
// three at x means at least x + 1. Read on the other end, the same says no solution starts with
// such a turn, so those turns are not tried; the search extends the end that has fewer turns
// left to try (nxopt).
//
// Table: Mod3Table (the phase-1 table; distances tracked from the parent, the position's end
// only) or NibbleTable (the large table; exact entries, both ends).
template <class Table>
constexpr bool kExact = std::is_same_v<Table, NibbleTable>;

template <class Table>
class Ida {
  static constexpr bool kBothEnds = kExact<Table>;
  static constexpr int kSideShift = 5;  // path entries: side << 5 | move

 public:
  Ida(const SolverTables& t, const Refinement& r, const Table& table, const CubieCube& cube,
      SearchBudget& budget)
      : t_(t), r_(r), table_(table), cube_(cube), budget_(budget) {
    // The far end's coordinates come from AxisView: no extra coordinate, or the corner one.
    if (kBothEnds && r.size != 1 && r.size != kCombs)
      throw std::logic_error("optimal solver: an exact table needs no extra coordinate or the "
                             "corner combination");
    for (int k = 0; k < kAxes; ++k) {
      for (int m = 0; m < kMoves; ++m) {
        axis_move_[k][m] = static_cast<std::uint8_t>(rotate_axis_move(k, m));
        const int face = move_face(axis_move_[k][m]);
        if (face == static_cast<int>(Face::U) || face == static_cast<int>(Face::D))
          move_axis_[m] = static_cast<std::uint8_t>(k);
      }
    }
  }

  [[nodiscard]] State state_of(const CubieCube& cube) const {
    State s{};
    s.end[0] = end_of(cube);
    if constexpr (kBothEnds) s.end[1] = end_of(cube.inverse());
    return s;
  }

  [[nodiscard]] int bound(const State& s) const {
    int b = std::max(corner_bound(s.end[0]), axes_bound(s.end[0].dist));
    if constexpr (kBothEnds) b = std::max(b, axes_bound(s.end[1].dist));
    return b;
  }

  // Depth-first search for a solution of exactly `togo` more moves.
  bool search(const State& s, int depth, int togo, std::array<int, 2> last_face) {
    if (togo == 0) return solved_by_path(depth);
    if (frontier_ != nullptr && depth == frontier_depth_) {
      frontier_->push_back(FrontierNode{s, path_, last_face});
      return false;
    }
    int side = 0;
    unsigned barred = barred_axes(s, 0, togo);
    if constexpr (kBothEnds) {
      const unsigned other = barred_axes(s, 1, togo);
      if (std::popcount(other) > std::popcount(barred)) side = 1, barred = other;
    }
    const End& near = s.end[side];
    // All children's table entries (random reads in 35 MB or 5 GB, three per child) are
    // prefetched before any is used, so the memory latencies overlap.
    std::array<Child, kMoves> children;
    int n = 0;
    for (int m = 0; m < kMoves; ++m) {
      if (!allowed_after(move_face(m), last_face[side]) || (barred >> move_axis_[m] & 1U) != 0)
        continue;
      Child& c = children[n++];
      c.move = m;
      move_near(near, m, c.state.end[side]);
    }
    for (int i = 0; i < n; ++i) near_indexes(children[i].state.end[side], children[i]);
    // The near end's entries first; with both ends, the survivors' far entries are then
    // prefetched together before any is read.
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      if (budget_.tick() || cancelled()) return false;
      Child& c = children[i];
      End& e = c.state.end[side];
      if (t_.corners[c.corner_index] >= togo || !near_below(near, e, c.index, togo)) continue;
      if constexpr (kBothEnds) {
        move_far(s.end[1 - side], c, 1 - side);
        if (kept != i) children[kept] = c;
        ++kept;
      } else if (descend(c, 0, depth, togo, last_face)) {
        return true;
      }
      if (budget_.exhausted() || cancelled()) return false;
    }
    if constexpr (kBothEnds) {
      for (int i = 0; i < kept; ++i) far_indexes(children[i], 1 - side);
      for (int i = 0; i < kept; ++i) {
        Child& c = children[i];
        if (!far_below(c, 1 - side, togo)) continue;
        c.state.end[side].cube = near.cube * move_cube(c.move);
        if (descend(c, side, depth, togo, last_face)) return true;
        if (budget_.exhausted() || cancelled()) return false;
      }
    }
    return false;
  }

  // Instead of going deeper than `depth`, record the nodes there (for the threads to share).
  void collect_frontier(int depth, std::vector<FrontierNode>* out) {
    frontier_depth_ = depth;
    frontier_ = out;
  }
  // Searches below a recorded node, giving up once a node listed before `item` has a solution.
  void start_below(const FrontierNode& node, const std::atomic<int>* first_solved, int item) {
    path_ = node.path;
    first_solved_ = first_solved;
    item_ = item;
  }

  // The solution found, of `length` moves: the position's moves, then the inverse's reversed
  // and inverted.
  [[nodiscard]] std::vector<FaceTurn> path(int length) const {
    std::vector<FaceTurn> front, back;
    for (int i = 0; i < length; ++i) {
      const int m = path_[i] & ((1 << kSideShift) - 1);
      if ((path_[i] >> kSideShift) == 0) {
        front.push_back(move_turn(m));
      } else {
        back.push_back(move_turn(inverse_move(m)));
      }
    }
    front.insert(front.end(), back.rbegin(), back.rend());
    return front;
  }

 private:
  struct Child {
    State state;
    std::array<std::size_t, kAxes> index;  // in the table, per axis (near end, then far)
    std::size_t corner_index;              // in the corner table
    int move;
  };

  [[nodiscard]] End end_of(const CubieCube& cube) const {
    End e{};
    for (int k = 0; k < kAxes; ++k) {
      const CubieCube r = rotate_axis(cube, k);
      e.twist[k] = static_cast<std::uint16_t>(twist(r));
      e.flip[k] = static_cast<std::uint16_t>(flip(r));
      e.slice[k] = static_cast<std::uint16_t>(slice(r));
      e.extra[k] = static_cast<std::uint8_t>(r_.coordinate(r));
      if constexpr (kBothEnds) {
        e.dist[k] = static_cast<std::uint8_t>(
            table_.get(refined_index(t_, r_, e.twist[k], e.flip[k], e.slice[k], e.extra[k])));
      } else {
        e.dist[k] = static_cast<std::uint8_t>(
            refined_distance(t_, r_, table_, e.twist[k], e.flip[k], e.slice[k], e.extra[k]));
      }
    }
    e.corner_perm = static_cast<std::uint16_t>(corner_perm(cube));
    if constexpr (kBothEnds) e.cube = cube;
    return e;
  }

  // The corners' exact distance (the same at both ends: a cube's inverse is as far).
  [[nodiscard]] std::size_t corner_index(const End& e) const {
    const std::uint32_t cc = t_.corner_perm_classes.raw_to_class[e.corner_perm];
    return std::size_t{cc >> 4} * kTwists + t_.twist_conj[e.twist[0] * kSyms + (cc & 15U)];
  }
  [[nodiscard]] int corner_bound(const End& e) const { return t_.corners[corner_index(e)]; }

  // The bound of three axis distances: their maximum, plus one when all three are equal.
  static int axes_bound(const std::array<std::uint8_t, kAxes>& d) {
    const int hi = std::max({d[0], d[1], d[2]});
    return hi + (hi > 0 && d[0] == d[1] && d[1] == d[2] ? 1 : 0);
  }

  // The axes whose turns cannot come next at end `side` in a solution of `togo` moves: where the
  // other end's entry is `togo` (no solution starts there), and for the last move where this
  // end's entry is 1 (no solution ends there).
  [[nodiscard]] unsigned barred_axes(const State& s, int side, int togo) const {
    unsigned barred = 0;
    for (int k = 0; k < kAxes; ++k) {
      if constexpr (kBothEnds) {
        if (s.end[1 - side].dist[k] >= togo) barred |= 1U << k;
      }
      if (togo == 1 && s.end[side].dist[k] >= 1) barred |= 1U << k;
    }
    return barred;
  }

  bool descend(const Child& c, int side, int depth, int togo, std::array<int, 2> last_face) {
    path_[depth] = static_cast<std::uint8_t>(side << kSideShift | c.move);
    last_face[side] = move_face(c.move);
    return search(c.state, depth + 1, togo - 1, last_face);
  }

  void prefetch(std::size_t index) const {
    if constexpr (kBothEnds) {
      table_.prefetch(index);
    } else {
      __builtin_prefetch(&table_.words[index >> 5]);
    }
  }

  // The near end moved by m (move tables; its cube is multiplied only if the child is kept).
  // The symmetry-class entries its table indexes need (4 MB, mostly out of cache next to a 5 GB
  // table) are prefetched for all children before any index is computed.
  void move_near(const End& from, int m, End& e) const {
    for (int k = 0; k < kAxes; ++k) {
      const int mk = axis_move_[k][m];
      e.twist[k] = t_.twist_move[from.twist[k] * kMoves + mk];
      e.flip[k] = t_.flip_move[from.flip[k] * kMoves + mk];
      e.slice[k] = t_.slice_move[from.slice[k] * kMoves + mk];
      e.extra[k] = static_cast<std::uint8_t>(r_.move[from.extra[k] * kMoves + mk]);
      __builtin_prefetch(&t_.flip_slice_classes.raw_to_class[flip_slice(e.flip[k], e.slice[k])]);
    }
    e.corner_perm = t_.corner_perm_move[from.corner_perm * kMoves + m];
  }

  void near_indexes(const End& e, Child& c) const {
    for (int k = 0; k < kAxes; ++k) {
      c.index[k] = refined_index(t_, r_, e.twist[k], e.flip[k], e.slice[k], e.extra[k]);
      prefetch(c.index[k]);
    }
    c.corner_index = corner_index(e);
    __builtin_prefetch(&t_.corners[c.corner_index]);
  }

  [[nodiscard]] int child_distance(int parent, std::size_t index) const {
    if constexpr (kBothEnds) {
      return table_.get(index);
    } else {
      return next_distance(parent, table_.get(index));
    }
  }

  // Sets the moved end's distances; false if they rule out a solution in `togo - 1` moves.
  bool near_below(const End& parent, End& e, const std::array<std::size_t, kAxes>& index,
                  int togo) const {
    for (int k = 0; k < kAxes; ++k) {
      const int d = child_distance(parent.dist[k], index[k]);
      if (d >= togo) return false;
      e.dist[k] = static_cast<std::uint8_t>(d);
    }
    return axes_bound(e.dist) < togo;
  }

  // The far end gets m^-1 in front: along the move's own axis its coordinates and entry stay
  // (that axis' turns leave them alone); the two others are read off the cube. Staged like the
  // near end's: class entries prefetched, then table entries.
  void move_far(const End& from, Child& c, int far) const {
    End& e = c.state.end[far];
    e = from;
    e.cube = move_cube(inverse_move(c.move)) * from.cube;
    const int own = move_axis_[c.move];
    for (int k = 0; k < kAxes; ++k) {
      if (k == own) continue;
      const AxisCoordinates a = axis_views()[k].coordinates(e.cube);
      e.twist[k] = static_cast<std::uint16_t>(a.twist);
      e.flip[k] = static_cast<std::uint16_t>(a.flip);
      e.slice[k] = static_cast<std::uint16_t>(a.slice);
      e.extra[k] = static_cast<std::uint8_t>(r_.size == 1 ? 0 : a.corner_comb);
      __builtin_prefetch(&t_.flip_slice_classes.raw_to_class[flip_slice(a.flip, a.slice)]);
    }
  }

  void far_indexes(Child& c, int far) const {
    const End& e = c.state.end[far];
    const int own = move_axis_[c.move];
    for (int k = 0; k < kAxes; ++k) {
      if (k == own) continue;
      c.index[k] = refined_index(t_, r_, e.twist[k], e.flip[k], e.slice[k], e.extra[k]);
      prefetch(c.index[k]);
    }
  }

  bool far_below(Child& c, int far, int togo) const {
    End& e = c.state.end[far];
    const int own = move_axis_[c.move];
    for (int k = 0; k < kAxes; ++k) {
      if (k == own) continue;
      const int d = table_.get(c.index[k]);
      if (d >= togo) return false;
      e.dist[k] = static_cast<std::uint8_t>(d);
    }
    if (e.dist[own] >= togo || axes_bound(e.dist) >= togo) return false;
    e.corner_perm = static_cast<std::uint16_t>(corner_perm(e.cube));
    return true;
  }

  // The heuristic at 0 leaves edges permuted inside their slices possible: check the cubies.
  [[nodiscard]] bool solved_by_path(int length) const { return solves(cube_, path(length)); }

  [[nodiscard]] bool cancelled() const {
    return first_solved_ != nullptr && first_solved_->load(std::memory_order_relaxed) < item_;
  }

  const SolverTables& t_;
  const Refinement& r_;
  const Table& table_;
  const CubieCube& cube_;
  SearchBudget& budget_;
  std::array<std::array<std::uint8_t, kMoves>, kAxes> axis_move_{};
  std::array<std::uint8_t, kMoves> move_axis_{};  // the axis whose view makes m a U or D turn
  std::array<std::uint8_t, kMaxDepth> path_{};
  std::vector<FrontierNode>* frontier_ = nullptr;
  int frontier_depth_ = 0;
  const std::atomic<int>* first_solved_ = nullptr;
  int item_ = 0;
};

// Below this depth one thread searches; deeper iterations are split at kSplitDepth.
constexpr int kSplitDepth = 3;

template <class Table>
struct SearchContext {
  const SolverTables& t;
  const Refinement& r;
  const Table& table;
  const CubieCube& cube;
  const SolveOptions& options;
};

struct DepthResult {
  bool solved = false;
  bool exhausted = false;
  std::vector<FaceTurn> turns;
  long long nodes = 0;
};

// One IDA* iteration on `threads` threads: the nodes at kSplitDepth are listed in the order
// one thread would visit them and handed out in that order; the solution kept is the one below
// the first listed node that has one, so the answer is the one-thread answer whatever the count.
template <class Table>
DepthResult search_depth_in_threads(const SearchContext<Table>& x, const State& start, int depth,
                                    int threads, double budget_left_ms) {
  DepthResult result;
  std::vector<FrontierNode> frontier;
  {
    SearchBudget budget(budget_left_ms, x.options.budget_clock);
    Ida<Table> lister(x.t, x.r, x.table, x.cube, budget);
    lister.collect_frontier(kSplitDepth, &frontier);
    lister.search(start, 0, depth, {-1, -1});  // depth > kSplitDepth: nothing is solved here
    result.nodes += budget.nodes();
    if (budget.exhausted()) {
      result.exhausted = true;
      return result;
    }
  }
  std::atomic<int> next{0};
  std::atomic<int> first_solved{std::numeric_limits<int>::max()};
  std::vector<DepthResult> per_thread(static_cast<std::size_t>(threads));
  std::vector<int> solved_item(static_cast<std::size_t>(threads),
                               std::numeric_limits<int>::max());
  auto work = [&](int w) {
    DepthResult& mine = per_thread[static_cast<std::size_t>(w)];
    SearchBudget budget(budget_left_ms, x.options.budget_clock);
    Ida<Table> ida(x.t, x.r, x.table, x.cube, budget);
    for (int i = next++; i < static_cast<int>(frontier.size()); i = next++) {
      if (i > first_solved.load()) break;
      const FrontierNode& node = frontier[static_cast<std::size_t>(i)];
      ida.start_below(node, &first_solved, i);
      if (ida.search(node.state, kSplitDepth, depth - kSplitDepth, node.last_face)) {
        mine.solved = true;
        mine.turns = ida.path(depth);
        solved_item[static_cast<std::size_t>(w)] = i;
        int seen = first_solved.load();
        while (i < seen && !first_solved.compare_exchange_weak(seen, i)) {
        }
        break;  // later nodes cannot come first
      }
      if (budget.exhausted()) break;
    }
    mine.exhausted = budget.exhausted();
    mine.nodes = budget.nodes();
  };
  {
    std::vector<std::jthread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);
  }
  int best = std::numeric_limits<int>::max();
  for (std::size_t w = 0; w < per_thread.size(); ++w) {
    result.nodes += per_thread[w].nodes;
    result.exhausted = result.exhausted || per_thread[w].exhausted;
    if (per_thread[w].solved && solved_item[w] < best) {
      best = solved_item[w];
      result.solved = true;
      result.turns = per_thread[w].turns;
    }
  }
  return result;
}

template <class Table>
DepthResult search_depth(const SearchContext<Table>& x, const State& start, int depth,
                         double budget_left_ms) {
  const int threads = std::max(1, x.options.threads);
  if (threads > 1 && depth > kSplitDepth + 2)
    return search_depth_in_threads(x, start, depth, threads, budget_left_ms);
  DepthResult result;
  SearchBudget budget(budget_left_ms, x.options.budget_clock);
  Ida<Table> ida(x.t, x.r, x.table, x.cube, budget);
  result.solved = ida.search(start, 0, depth, {-1, -1});
  if (result.solved) result.turns = ida.path(depth);
  result.exhausted = budget.exhausted();
  result.nodes = budget.nodes();
  return result;
}

template <class Table>
Solution run(const SearchContext<Table>& x) {
  SearchBudget total(x.options.time_limit_ms, x.options.budget_clock);
  SearchBudget unused(1);
  const Ida<Table> root(x.t, x.r, x.table, x.cube, unused);
  const State start = root.state_of(x.cube);
  long long nodes = 0;
  for (int depth = root.bound(start); depth <= x.options.max_length; ++depth) {
    const DepthResult d = search_depth(x, start, depth, x.options.time_limit_ms - total.used_ms());
    nodes += d.nodes;
    if (d.solved) {
      Solution s;
      s.turns = d.turns;
      if (!solves(x.cube, s.turns))
        throw std::logic_error("optimal solver: internal error, solution does not solve");
      s.optimal_proven = true;
      s.nodes = nodes;
      s.elapsed_ms = total.elapsed_ms();
      return s;
    }
    if (d.exhausted) {
      throw SolveError(
          "optimal search reached the time limit of " +
          std::to_string(static_cast<long long>(x.options.time_limit_ms)) +
          " ms: no solution shorter than " + std::to_string(depth) + " moves exists, depth " +
          std::to_string(depth) + " not finished" +
          (kExact<Table> ? "" : " (without the large table, which makes it far faster)"));
    }
  }
  throw SolveError("no solution of at most " + std::to_string(x.options.max_length) +
                   " moves exists");
}

}  // namespace

OptimalSolver::OptimalSolver() : OptimalSolver(solver_tables()) {}
OptimalSolver::OptimalSolver(const SolverTables& tables, const OptimalTable* large)
    : t_(tables), large_(large), trivial_(std::make_unique<Refinement>(trivial_refinement())) {}
OptimalSolver::~OptimalSolver() = default;

int OptimalSolver::lower_bound(const CubieCube& cube, OptimalTableUse use) const {
  const OptimalTable* large = large_ != nullptr ? large_ : optimal_table(use);
  SearchBudget unused(1);
  if (large != nullptr) {
    const Ida<NibbleTable> ida(t_, large->refinement, large->table, cube, unused);
    return ida.bound(ida.state_of(cube));
  }
  const Ida<Mod3Table> ida(t_, *trivial_, t_.phase1, cube, unused);
  return ida.bound(ida.state_of(cube));
}

Solution OptimalSolver::solve(const CubieCube& cube, const SolveOptions& options) {
  if (options.max_length < 0 || options.max_length > kMaxDepth)
    throw SolveError("max length out of range");
  const OptimalTable* large = large_ != nullptr ? large_ : optimal_table(options.optimal_table);
  if (large != nullptr)
    return run(SearchContext<NibbleTable>{t_, large->refinement, large->table, cube, options});
  return run(SearchContext<Mod3Table>{t_, *trivial_, t_.phase1, cube, options});
}

}  // namespace bimanip::cube
