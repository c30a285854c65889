#include "cube/phase1_table.hpp"

#include <array>
#include <bit>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "cube/table_cache.hpp"

namespace bimanip::cube {
namespace {

constexpr int kMaxRefinement = 128;  // a row's entries fit a two-word mask
constexpr int kMaxDepth = 20;        // God's number bounds every refined distance
constexpr std::size_t kLogAbove = std::size_t{1} << 32;  // tables that take minutes log layers

// The entries of one row to work on, as bits.
struct RowMask {
  std::uint64_t bits[2] = {0, 0};
  void set(int e) { bits[e >> 6] |= std::uint64_t{1} << (e & 63); }
  void clear(int e) { bits[e >> 6] &= ~(std::uint64_t{1} << (e & 63)); }
  [[nodiscard]] bool empty() const { return (bits[0] | bits[1]) == 0; }
  template <class F>
  void for_each(F f) const {
    for (int h = 0; h < 2; ++h) {
      for (std::uint64_t b = bits[h]; b != 0; b &= b - 1) f(h * 64 + std::countr_zero(b));
    }
  }
};

// 1 if entry j was unknown (it is now `residue`), else 0.
std::size_t set_if_unknown(Mod3Table& table, std::size_t j, int residue) {
  if (table.get(j) != kUnknownResidue) return 0;
  table.set(j, residue);
  return 1;
}

// Where each move takes each flip-slice class representative (class << 4 | symmetry): the same
// for every twist of a row, so computed once per class and move.
std::vector<std::uint32_t> class_moves(const SolverTables& t) {
  const SymClasses& fs = t.flip_slice_classes;
  std::vector<std::uint32_t> moves(fs.rep.size() * kMoves);
  for (std::size_t c = 0; c < fs.rep.size(); ++c) {
    const int sl = static_cast<int>(fs.rep[c] / kFlips);
    const int fl = static_cast<int>(fs.rep[c] % kFlips);
    for (int m = 0; m < kMoves; ++m) {
      moves[c * kMoves + m] =
          fs.raw_to_class[flip_slice(t.flip_move[fl * kMoves + m], t.slice_move[sl * kMoves + m])];
    }
  }
  return moves;
}

// The phase-1 table alone: per entry, no row masks (for one value a row, ~1.7x faster than
// RefinedBuilder).
class Phase1Builder {
 public:
  explicit Phase1Builder(const SolverTables& t)
      : t_(t),
        classes_(static_cast<std::size_t>(t.flip_slice_classes.count())),
        size_(classes_ * kTwists),
        table_(Mod3Table::unknown(size_)),
        class_move_(class_moves(t)) {}

  Mod3Table build() {
    table_.set(0, 0);
    std::size_t known = 1;
    for (int depth = 0; known < size_; ++depth) {
      const std::size_t found = known > size_ / 3 ? backward(depth) : forward(depth);
      if (found == 0) throw std::logic_error("phase-1 table: states unreachable from the subgroup");
      known += found;
    }
    return std::move(table_);
  }

 private:
  // The entry reached from (class c, twist tw) by move m.
  [[nodiscard]] std::size_t neighbor(std::size_t c, int tw, int m, unsigned* cls) const {
    const std::uint32_t rc = class_move_[c * kMoves + m];
    *cls = rc >> 4;
    return std::size_t{*cls} * kTwists +
           t_.twist_conj[t_.twist_move[tw * kMoves + m] * kSyms + (rc & 15U)];
  }

  template <class Visit>
  void for_each_entry(int residue, Visit visit) const {
    for (std::size_t w = 0; w < table_.words.size(); ++w) {
      for (std::uint64_t hits = table_.matches(w, residue); hits != 0; hits &= hits - 1) {
        const std::size_t i = w * 32 + static_cast<std::size_t>(std::countr_zero(hits)) / 2;
        if (i < size_) visit(i / kTwists, static_cast<int>(i % kTwists), i);
      }
    }
  }

  std::size_t forward(int depth) {
    std::size_t found = 0;
    const int next = (depth + 1) % 3;
    auto mark = [&](std::size_t j) { found += set_if_unknown(table_, j, next); };
    // Entries of depth - 3 match too; their neighbours are all known, so they add nothing.
    for_each_entry(depth % 3, [&](std::size_t c, int tw, std::size_t) {
      for (int m = 0; m < kMoves; ++m) {
        unsigned cls = 0;
        const std::size_t j = neighbor(c, tw, m, &cls);
        mark(j);
        // A class fixed by some symmetries: the twists equivalent under them are the same state.
        const int tw2 = static_cast<int>(j % kTwists);
        for (unsigned stab = t_.flip_slice_classes.stabilizer[cls] >> 1U, s = 1; stab != 0;
             stab >>= 1U, ++s) {
          if ((stab & 1U) != 0) mark(std::size_t{cls} * kTwists + t_.twist_conj[tw2 * kSyms + s]);
        }
      }
    });
    return found;
  }

  std::size_t backward(int depth) {
    std::size_t found = 0;
    const int here = depth % 3;
    for_each_entry(kUnknownResidue, [&](std::size_t c, int tw, std::size_t i) {
      for (int m = 0; m < kMoves; ++m) {
        unsigned cls = 0;
        if (table_.get(neighbor(c, tw, m, &cls)) == here) {
          table_.set(i, (depth + 1) % 3);
          ++found;
          return;
        }
      }
    });
    return found;
  }

  const SolverTables& t_;
  std::size_t classes_, size_;
  Mod3Table table_;
  std::vector<std::uint32_t> class_move_;
};

class RefinedBuilder {
 public:
  RefinedBuilder(const SolverTables& t, const Refinement& r, NibbleTable* exact)
      : t_(t),
        r_(r),
        exact_(exact),
        e_(static_cast<std::size_t>(r.size)),
        rows_(static_cast<std::size_t>(t.flip_slice_classes.count()) * kTwists),
        size_(rows_ * e_),
        table_(Mod3Table::unknown(size_)),
        class_move_(class_moves(t)),
        perm_(std::size_t{kMoves} * kSyms * e_) {
    if (r.size < 1 || r.size > kMaxRefinement ||
        r.move.size() != static_cast<std::size_t>(r.size) * kMoves ||
        r.conj.size() != static_cast<std::size_t>(r.size) * kSyms)
      throw std::invalid_argument("refined phase-1 table: malformed refinement coordinate");
    if (exact != nullptr && exact->words.size() != (size_ + 15) / 16)
      throw std::invalid_argument("refined phase-1 table: the exact table has the wrong size");
    // The extra coordinate moved by m, then seen through s: one permutation of a row per (m, s).
    for (int m = 0; m < kMoves; ++m) {
      for (int s = 0; s < kSyms; ++s) {
        for (std::size_t e = 0; e < e_; ++e) {
          perm_[(m * kSyms + s) * e_ + e] =
              static_cast<std::uint8_t>(r.conj[r.move[e * kMoves + m] * kSyms + s]);
        }
      }
    }
  }

  Mod3Table build() {
    table_.set(static_cast<std::size_t>(r_.solved), 0);
    if (exact_ != nullptr) exact_->set(static_cast<std::size_t>(r_.solved), 0);
    std::size_t known = 1, frontier = 1;
    for (int depth = 0; known < size_; ++depth) {
      const auto start = std::chrono::steady_clock::now();
      // Backward once the frontier's 18 moves each cost more than the unknown entries' search
      // for a neighbour in it (a few looks each, most finding one).
      const bool backward = frontier * kMoves > (size_ - known) * 3;
      const std::size_t found = backward ? this->backward(depth) : forward(depth);
      if (found == 0 || depth >= kMaxDepth)
        throw std::logic_error("refined phase-1 table: states unreachable from solved");
      known += found;
      frontier = found;
      if (size_ > kLogAbove) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        log_table_progress("refined phase-1 table: depth " + std::to_string(depth + 1) + " (" +
                           (backward ? "backward" : "forward") + "): " + std::to_string(found) +
                           " entries, " + std::to_string(static_cast<int>(s)) + " s");
      }
    }
    return std::move(table_);
  }

 private:
  struct Target {
    std::size_t base;          // first entry of the target row
    const std::uint8_t* perm;  // extra coordinate -> its value in the target row
    unsigned cls;              // flip-slice class of the target row
    int tw;                    // twist of the target row
  };

  [[nodiscard]] Target target(std::size_t row, int m) const {
    const std::size_t c = row / kTwists;
    const int tw = static_cast<int>(row % kTwists);
    const std::uint32_t rc = class_move_[c * kMoves + m];
    const unsigned s = rc & 15U;
    Target x{};
    x.cls = rc >> 4;
    x.tw = t_.twist_conj[t_.twist_move[tw * kMoves + m] * kSyms + s];
    x.base = (std::size_t{x.cls} * kTwists + static_cast<std::size_t>(x.tw)) * e_;
    x.perm = &perm_[(static_cast<std::size_t>(m) * kSyms + s) * e_];
    return x;
  }

  // Calls visit(row, mask) for every row with an entry equal to `residue`, in order.
  template <class Visit>
  void for_each_row(int residue, Visit visit) const {
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::size_t row = kNone, row_begin = 0, row_end = 0;
    RowMask mask;
    for (std::size_t w = 0; w < table_.words.size(); ++w) {
      for (std::uint64_t hits = table_.matches(w, residue); hits != 0; hits &= hits - 1) {
        const std::size_t i = w * 32 + static_cast<std::size_t>(std::countr_zero(hits)) / 2;
        if (i >= size_) break;
        if (i >= row_end) {  // a new row (dividing only then: it is slow)
          if (row != kNone) visit(row, mask);
          row = e_ == 1 ? i : i / e_;
          row_begin = row * e_;
          row_end = row_begin + e_;
          mask = RowMask{};
        }
        mask.set(static_cast<int>(i - row_begin));
      }
    }
    if (row != kNone) visit(row, mask);
  }

  void prefetch(const Target& x) const {
    __builtin_prefetch(&table_.words[x.base >> 5]);
    __builtin_prefetch(&table_.words[(x.base + e_ - 1) >> 5]);
  }

  std::size_t forward(int depth) {
    std::size_t found = 0;
    const int next = (depth + 1) % 3;
    auto mark = [&](std::size_t j) {
      if (set_if_unknown(table_, j, next) == 0) return;
      ++found;
      if (exact_ != nullptr) exact_->set(j, depth + 1);
    };
    // Entries of depth - 3 match too; their neighbours are all known, so they add nothing.
    for_each_row(depth % 3, [&](std::size_t row, const RowMask& mask) {
      std::array<Target, kMoves> targets;
      for (int m = 0; m < kMoves; ++m) prefetch(targets[m] = target(row, m));
      for (const Target& x : targets) {
        const unsigned stab = t_.flip_slice_classes.stabilizer[x.cls] >> 1U;
        mask.for_each([&](int e) {
          const int e2 = x.perm[e];
          mark(x.base + static_cast<std::size_t>(e2));
          // A class fixed by some symmetries: the entries they relate are the same state.
          for (unsigned st = stab, s = 1; st != 0; st >>= 1U, ++s) {
            if ((st & 1U) == 0) continue;
            mark((std::size_t{x.cls} * kTwists + t_.twist_conj[x.tw * kSyms + s]) * e_ +
                 r_.conj[e2 * kSyms + s]);
          }
        });
      }
    });
    return found;
  }

  std::size_t backward(int depth) {
    std::size_t found = 0;
    const int here = depth % 3;
    const int next = (depth + 1) % 3;
    for_each_row(kUnknownResidue, [&](std::size_t row, RowMask mask) {
      // Most rows are done after a few moves: their targets are computed (and prefetched) a
      // batch at a time.
      constexpr int kBatch = 6;
      for (int m0 = 0; m0 < kMoves; m0 += kBatch) {
        std::array<Target, kBatch> targets;
        for (int b = 0; b < kBatch; ++b) prefetch(targets[b] = target(row, m0 + b));
        for (const Target& x : targets) {
          mask.for_each([&](int e) {
            if (table_.get(x.base + x.perm[e]) != here) return;
            table_.set(row * e_ + static_cast<std::size_t>(e), next);
            if (exact_ != nullptr) exact_->set(row * e_ + static_cast<std::size_t>(e), depth + 1);
            mask.clear(e);
            ++found;
          });
          if (mask.empty()) return;
        }
      }
    });
    return found;
  }

  const SolverTables& t_;
  const Refinement& r_;
  NibbleTable* exact_;
  std::size_t e_, rows_, size_;
  Mod3Table table_;
  std::vector<std::uint32_t> class_move_;
  std::vector<std::uint8_t> perm_;
};

}  // namespace

Mod3Table build_phase1_table(const SolverTables& t) { return Phase1Builder(t).build(); }

int phase1_distance(const SolverTables& t, int tw, int fl, int sl) {
  static const Refinement none = trivial_refinement();
  return refined_distance(t, none, t.phase1, tw, fl, sl, 0);
}

Refinement trivial_refinement() {
  Refinement r;
  r.size = 1;
  r.coordinate = [](const CubieCube&) { return 0; };
  r.move = MoveTable(kMoves, 0);
  r.conj = MoveTable(kSyms, 0);
  return r;
}

Mod3Table build_refined_phase1_table(const SolverTables& t, const Refinement& r,
                                     NibbleTable* exact) {
  return RefinedBuilder(t, r, exact).build();
}

int refined_distance(const SolverTables& t, const Refinement& r, const Mod3Table& table, int tw,
                     int fl, int sl, int e) {
  int dist = 0;
  int residue = table.get(refined_index(t, r, tw, fl, sl, e));
  while (tw != 0 || fl != 0 || sl != 0 || e != r.solved) {
    // A neighbour one residue lower is one move closer (neighbours differ by at most one).
    const int lower = (residue + 2) % 3;
    int m = 0;
    for (; m < kMoves; ++m) {
      const int tw2 = t.twist_move[tw * kMoves + m];
      const int fl2 = t.flip_move[fl * kMoves + m];
      const int sl2 = t.slice_move[sl * kMoves + m];
      const int e2 = r.move[e * kMoves + m];
      if (table.get(refined_index(t, r, tw2, fl2, sl2, e2)) == lower) {
        tw = tw2, fl = fl2, sl = sl2, e = e2, residue = lower;
        break;
      }
    }
    if (m == kMoves || ++dist > kMaxDepth)
      throw std::logic_error("optimal table: no path down to solved (corrupt table)");
  }
  return dist;
}

}  // namespace bimanip::cube
