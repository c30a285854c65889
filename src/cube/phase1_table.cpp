#include "bimanip/cube/phase1_table.hpp"

#include <bit>
#include <stdexcept>

namespace bimanip::cube {
namespace {

constexpr int kMaxPhase1Depth = 12;  // phase 1's God's number

// One breadth-first layer: entries at `depth` known, the next layer's still unknown.
class Phase1Builder {
 public:
  explicit Phase1Builder(const SolverTables& t)
      : t_(t),
        classes_(static_cast<std::size_t>(t.flip_slice_classes.count())),
        size_(classes_ * kTwists),
        table_(Mod3Table::unknown(size_)),
        class_move_(classes_ * kMoves) {
    // Where each move takes each class representative (class << 4 | symmetry): the same for all
    // 2187 twists of the row, so computed once.
    const SymClasses& fs = t.flip_slice_classes;
    for (std::size_t c = 0; c < classes_; ++c) {
      const int sl = static_cast<int>(fs.rep[c] / kFlips);
      const int fl = static_cast<int>(fs.rep[c] % kFlips);
      for (int m = 0; m < kMoves; ++m) {
        class_move_[c * kMoves + m] = fs.raw_to_class[flip_slice(t.flip_move[fl * kMoves + m],
                                                                 t.slice_move[sl * kMoves + m])];
      }
    }
  }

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
    auto mark = [&](std::size_t j) {
      if (table_.get(j) != kUnknownResidue) return;
      table_.set(j, next);
      ++found;
    };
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

}  // namespace

Mod3Table build_phase1_table(const SolverTables& t) { return Phase1Builder(t).build(); }

int phase1_distance(const SolverTables& t, int tw, int fl, int sl) {
  int dist = 0;
  int residue = phase1_residue(t, tw, fl, sl);
  while (tw != 0 || fl != 0 || sl != 0) {
    // A neighbour one residue lower is one move closer (neighbours differ by at most one).
    const int lower = (residue + 2) % 3;
    int m = 0;
    for (; m < kMoves; ++m) {
      const int tw2 = t.twist_move[tw * kMoves + m];
      const int fl2 = t.flip_move[fl * kMoves + m];
      const int sl2 = t.slice_move[sl * kMoves + m];
      if (phase1_residue(t, tw2, fl2, sl2) == lower) {
        tw = tw2, fl = fl2, sl = sl2, residue = lower;
        break;
      }
    }
    if (m == kMoves || ++dist > kMaxPhase1Depth)
      throw std::logic_error("phase-1 table: no path down to the subgroup (corrupt table)");
  }
  return dist;
}

}  // namespace bimanip::cube
