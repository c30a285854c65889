#pragma once
// The phase-1 pruning table: the exact distance of every phase-1 state (twist, flip, UD-slice)
// to the subgroup <U,D,R2,L2,F2,B2>, indexed by flip-slice class (64,430) x the twist seen from
// the class representative (2,187), 2 bits an entry (distance mod 3): 35 MB instead of 554 MB
// for the raw states. Exact, so phase 1 only ever expands moves that can still reach the
// subgroup in the moves left.

#include <cstddef>
#include <cstdint>

#include "cube/flip_slice_classes.hpp"
#include "cube/mod3_table.hpp"
#include "cube/nibble_table.hpp"
#include "cube/solver_tables.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {

// Needs the twist/flip/slice move tables, twist_conj and flip_slice_classes of `t`. Breadth-first
// by rows: forward from the subgroup while the frontier is small, then backward (each unknown
// entry looks for a neighbour in the last layer).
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

// Refined phase-1 tables (the optimal solver's large table, optimal_table.hpp): the distance to
// the subgroup's states where an extra coordinate is solved too. With no extra coordinate (one
// value) the refined builder makes the phase-1 table (the slow tests check that; the phase-1
// table itself comes from a per-entry builder, faster for one value a row).
//
// The extra coordinate: `size` values (at most 128), move table [e * 18 + m], conjugation table
// [e * 16 + s] (well defined under D4h).
struct Refinement {
  int size = 1;
  int solved = 0;                                 // the value of the solved cube
  int (*coordinate)(const CubieCube&) = nullptr;  // the value of any cube
  MoveTable move;
  MoveTable conj;
};
Refinement trivial_refinement();  // one value: the phase-1 table itself

// Breadth-first search from solved (exact distances, mod 3), row by row (a row: one flip-slice
// class and twist, all values of the extra coordinate), so each move's target row is one cache
// line or two. With `exact`, also writes each entry's distance itself there (sized for the
// table, all unknown).
Mod3Table build_refined_phase1_table(const SolverTables& t, const Refinement& r,
                                     NibbleTable* exact = nullptr);

// The entry of a state in a refined table (flip-slice class, twist and extra coordinate seen
// through the same symmetry).
inline std::size_t refined_index(const SolverTables& t, const Refinement& r, int tw, int fl, int sl,
                                 int e) {
  const std::uint32_t fs = t.flip_slice_classes.raw_to_class[flip_slice(fl, sl)];
  const unsigned s = fs & 15U;
  return (std::size_t{fs >> 4} * kTwists + t.twist_conj[tw * kSyms + s]) *
             static_cast<std::size_t>(r.size) +
         r.conj[e * kSyms + s];
}
// The exact distance of a state, walking down the table (throws on a corrupt table).
int refined_distance(const SolverTables& t, const Refinement& r, const Mod3Table& table, int tw,
                     int fl, int sl, int e);

}  // namespace bimanip::cube
