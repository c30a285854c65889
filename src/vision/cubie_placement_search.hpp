#pragma once
// Exact search for the cheapest placements of N cubies into N slots with O orientations each,
// subject to the orientation sum being 0 mod O, keeping the two best for each permutation parity.
// A dynamic programme over (set of used cubies, orientation sum, parity); slot k is filled by the
// k-th choice, so the parity of the permutation grows by the inversions each choice adds. States
// whose cost plus a lower bound of the rest exceeds `upper_bound` are dropped.

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace bimanip::vision::detail {

template <int N, int O>
struct Placement {
  double cost = std::numeric_limits<double>::infinity();
  std::array<std::uint8_t, N> cubie{};  // cubie in each slot
  std::array<std::uint8_t, N> ori{};    // its orientation
};

template <int N, int O>
class CubiePlacementSearch {
 public:
  using Costs = std::array<std::array<std::array<double, O>, N>, N>;  // [slot][cubie][orientation]
  static constexpr int kBest = 2;

  // best[parity][rank]; missing entries have infinite cost.
  std::array<std::array<Placement<N, O>, kBest>, 2> run(const Costs& cost, double upper_bound) {
    std::array<double, N + 1> rest{};  // lower bound of the cost of slots k..N-1
    for (int k = N - 1; k >= 0; --k) {
      double m = std::numeric_limits<double>::infinity();
      for (int j = 0; j < N; ++j)
        for (int o = 0; o < O; ++o) m = std::min(m, cost[k][j][o]);
      rest[k] = rest[k + 1] + m;
    }
    entries_.assign(static_cast<std::size_t>(kStates) * kBest, Entry{});
    entries_[0].cost = 0.0;
    for (int mask = 0; mask < (1 << N) - 1; ++mask) {
      const int slot = std::popcount(static_cast<unsigned>(mask));
      for (int sum = 0; sum < O; ++sum)
        for (int par = 0; par < 2; ++par)
          for (int rank = 0; rank < kBest; ++rank)
            expand(cost, rest, upper_bound, mask, slot, sum, par, rank);
    }
    std::array<std::array<Placement<N, O>, kBest>, 2> best{};
    for (int par = 0; par < 2; ++par)
      for (int rank = 0; rank < kBest; ++rank)
        best[par][rank] = trace(index((1 << N) - 1, 0, par), rank);
    return best;
  }

 private:
  static constexpr int kStates = (1 << N) * O * 2;
  struct Entry {
    double cost = std::numeric_limits<double>::infinity();
    std::int32_t prev = -1;  // entry index it came from
    std::uint8_t cubie = 0, ori = 0;
  };
  static constexpr int index(int mask, int sum, int par) { return (mask * O + sum) * 2 + par; }

  void expand(const Costs& cost, const std::array<double, N + 1>& rest, double upper_bound,
              int mask, int slot, int sum, int par, int rank) {
    const int from = index(mask, sum, par) * kBest + rank;
    const double base = entries_[static_cast<std::size_t>(from)].cost;
    if (!(base + rest[slot] <= upper_bound)) return;
    for (int j = 0; j < N; ++j) {
      if (mask & (1 << j)) continue;
      const int inversions = std::popcount(static_cast<unsigned>(mask >> (j + 1))) & 1;
      for (int o = 0; o < O; ++o) {
        const double c = base + cost[slot][j][o];
        const int to = index(mask | (1 << j), (sum + o) % O, par ^ inversions);
        Entry* t = &entries_[static_cast<std::size_t>(to) * kBest];
        const Entry e{c, from, static_cast<std::uint8_t>(j), static_cast<std::uint8_t>(o)};
        if (c < t[0].cost) {
          t[1] = t[0];
          t[0] = e;
        } else if (c < t[1].cost) {
          t[1] = e;
        }
      }
    }
  }

  [[nodiscard]] Placement<N, O> trace(int state, int rank) const {
    Placement<N, O> p;
    int at = state * kBest + rank;
    p.cost = entries_[static_cast<std::size_t>(at)].cost;
    if (!(p.cost < std::numeric_limits<double>::infinity())) return p;
    for (int slot = N - 1; slot >= 0; --slot) {
      const Entry& e = entries_[static_cast<std::size_t>(at)];
      p.cubie[slot] = e.cubie;
      p.ori[slot] = e.ori;
      at = e.prev;
    }
    return p;
  }

  std::vector<Entry> entries_;
};

}  // namespace bimanip::vision::detail
