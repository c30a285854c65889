#pragma once
// The phase-1 pruning table: the exact distance of every phase-1 state (twist, flip, UD-slice)
// to the subgroup <U,D,R2,L2,F2,B2>, indexed by flip-slice class (64,430) x the twist seen from
// the class representative (2,187), 2 bits an entry (distance mod 3): 35 MB instead of 554 MB
// for the raw states. Exact, so phase 1 only ever expands moves that can still reach the
// subgroup in the moves left.

#include <cstddef>

#include "bimanip/cube/flip_slice_classes.hpp"
#include "bimanip/cube/mod3_table.hpp"
#include "bimanip/cube/solver_tables.hpp"
#include "bimanip/cube/symmetry.hpp"

namespace bimanip::cube {

// Needs the twist/flip/slice move tables, twist_conj and flip_slice_classes of `t`. Breadth-first
// by class rows: forward from the subgroup while the frontier is small, then backward (each
// unknown entry looks for a neighbour in the last layer).
Mod3Table build_phase1_table(const SolverTables& t);

inline std::size_t phase1_index(const SolverTables& t, int tw, int fl, int sl) {
  const std::uint32_t fs = t.flip_slice_classes.raw_to_class[flip_slice(fl, sl)];
  return std::size_t{fs >> 4} * kTwists + t.twist_conj[tw * kSyms + (fs & 15U)];
}
inline int phase1_residue(const SolverTables& t, int tw, int fl, int sl) {
  return t.phase1.get(phase1_index(t, tw, fl, sl));
}

// The exact distance to the subgroup, found by walking down the table (at most 12 steps).
int phase1_distance(const SolverTables& t, int tw, int fl, int sl);

}  // namespace bimanip::cube
