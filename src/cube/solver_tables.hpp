#pragma once
// Every table the two-phase and optimal solvers use, built together and shared read-only by all
// solver objects. Built in a few seconds; `solver_tables()` loads them from the cache file
// (table_cache.hpp) or builds and caches them, once per process, thread-safely.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cube/mod3_table.hpp"
#include "cube/move_tables.hpp"
#include "cube/pruning_tables.hpp"
#include "cube/sym_classes.hpp"

namespace bimanip::cube {

struct SolverTables {
  // Move tables: 18 wide for twist, flip, slice, corner permutation; 10 wide (phase-2 moves)
  // for the UD-edge and slice permutations.
  MoveTable twist_move, flip_move, slice_move, corner_perm_move, ud_edge_perm_move, slice_perm_move;
  MoveTable corner_comb_move, ud_edge_comb_move;
  // Conjugation tables by the 16 symmetries.
  MoveTable twist_conj, slice_conj, slice_perm_conj, corner_comb_conj, ud_edge_comb_conj;
  // Symmetry classes: flip-slice (phase 1), corner and UD-edge permutations (phase 2, optimal).
  SymClasses flip_slice_classes, corner_perm_classes, ud_edge_perm_classes;
  // Phase 1: the exact distance to <U,D,R2,L2,F2,B2> (phase1_table.hpp), flip-slice class x
  // twist, 2 bits an entry.
  Mod3Table phase1;
  // Phase 2: distance to solved within the subgroup, each table tying corners to edges.
  PruneTable corner_edge_comb;  // corner-perm class x UD-edge combination x slice permutation
  PruneTable edge_corner_comb;  // UD-edge-perm class x corner combination x slice permutation
  // Optimal solver: distance of the corners alone (all 18 moves).
  PruneTable corners;  // corner-permutation class x twist

  static SolverTables build();

  // Calls f(name, vector) for every table, in a fixed order: the cache file's layout.
  template <class Self, class F>
  static void for_each_table(Self& t, F&& f) {
    f("twist_move", t.twist_move);
    f("flip_move", t.flip_move);
    f("slice_move", t.slice_move);
    f("corner_perm_move", t.corner_perm_move);
    f("ud_edge_perm_move", t.ud_edge_perm_move);
    f("slice_perm_move", t.slice_perm_move);
    f("corner_comb_move", t.corner_comb_move);
    f("ud_edge_comb_move", t.ud_edge_comb_move);
    f("twist_conj", t.twist_conj);
    f("slice_conj", t.slice_conj);
    f("slice_perm_conj", t.slice_perm_conj);
    f("corner_comb_conj", t.corner_comb_conj);
    f("ud_edge_comb_conj", t.ud_edge_comb_conj);
    for (auto* c : {&t.flip_slice_classes, &t.corner_perm_classes, &t.ud_edge_perm_classes}) {
      f("classes.raw_to_class", c->raw_to_class);
      f("classes.rep", c->rep);
      f("classes.stabilizer", c->stabilizer);
    }
    f("phase1", t.phase1.words);
    f("corner_edge_comb", t.corner_edge_comb);
    f("edge_corner_comb", t.edge_corner_comb);
    f("corners", t.corners);
  }
  [[nodiscard]] std::size_t total_bytes() const;
  // True if every table has the size the search relies on (guards a file from another build).
  [[nodiscard]] bool consistent() const;
};

// The process-wide tables: loaded from the cache or built on first use, thread-safe.
const SolverTables& solver_tables();

}  // namespace bimanip::cube
