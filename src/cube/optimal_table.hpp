#pragma once
// The optimal solver's large pruning table: the exact distance to solved-orientation-and-slice
// (phase 1) refined by a small extra coordinate, here the places of the four D-layer corners
// (C(8,4) = 70). Indexed by flip-slice class (64,430) x twist from the class representative
// (2,187) x the extra coordinate conjugated the same way: 9.86e9 entries. The same coordinate as
// Rokicki's nxopt table of this size (corner combination and twist, edge flip and UD slice).
//
// Each entry is the exact distance in 4 bits (4.93 GB), not mod 3 like the phase-1 table: the
// search reads it for states it did not reach by a move (the inverse of its current state), so
// it cannot track distances from a parent. Built once (minutes, opt-in) and cached in its own
// file.
//
// Built by phase1_table.hpp's build_refined_phase1_table (the refinement is the corner
// combination's; with none, the same builder makes the phase-1 table).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "bimanip/cube/two_phase_solver.hpp"
#include "cube/nibble_table.hpp"
#include "cube/phase1_table.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {

Refinement corner_comb_refinement(const SolverTables& t);

struct OptimalTable {
  Refinement refinement;
  NibbleTable table;

  [[nodiscard]] std::size_t entries() const {
    return std::size_t{kFlipSliceClasses} * kTwists * static_cast<std::size_t>(refinement.size);
  }
};

// Builds the exact table of a refinement (the large table's, or a small one for tests).
OptimalTable build_optimal_table(const SolverTables& t, Refinement refinement);

std::filesystem::path optimal_table_file();  // next to the solver tables' cache file

// The process-wide table (loaded or built on first call that needs it, thread-safe), or null
// when `use` does not allow it or the file is missing and building not asked for.
const OptimalTable* optimal_table(OptimalTableUse use, TableLoadReport* report = nullptr);

}  // namespace bimanip::cube
