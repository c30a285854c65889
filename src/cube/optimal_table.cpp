#include "cube/optimal_table.hpp"

#include <functional>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

#include "cube/coordinates.hpp"
#include "cube/table_cache.hpp"

namespace bimanip::cube {

Refinement corner_comb_refinement(const SolverTables& t) {
  Refinement r;
  r.size = kCombs;
  r.coordinate = corner_comb;
  r.move = build_corner_comb_full_move_table();
  r.conj = t.corner_comb_conj;
  r.solved = corner_comb(CubieCube{});
  return r;
}

OptimalTable build_optimal_table(const SolverTables& t, Refinement refinement) {
  OptimalTable o{std::move(refinement), {}};
  o.table = NibbleTable::unknown(o.entries());
  build_refined_phase1_table(t, o.refinement, &o.table);
  return o;
}

// v2: exact distances in 4 bits (v1 had them mod 3).
std::filesystem::path optimal_table_file() { return table_cache_dir() / "optimal-table-v2.bin"; }

namespace {

struct ProcessOptimalTable {
  std::mutex mutex;
  bool tried = false;  // the file was looked for
  std::optional<OptimalTable> table;
  TableLoadReport report;
};

ProcessOptimalTable& process_optimal_table() {
  static ProcessOptimalTable p;
  return p;
}

}  // namespace

const OptimalTable* optimal_table(OptimalTableUse use, TableLoadReport* report) {
  if (use == OptimalTableUse::Off) return nullptr;
  ProcessOptimalTable& p = process_optimal_table();
  const std::lock_guard<std::mutex> lock(p.mutex);
  const bool build = use == OptimalTableUse::Build;
  if (!p.table && (!p.tried || build)) {
    p.tried = true;
    const SolverTables& t = solver_tables();
    OptimalTable o{corner_comb_refinement(t), {}};
    std::function<Mod3Table::Words()> builder;
    if (build) builder = [&] { return build_optimal_table(t, o.refinement).table.words; };
    std::optional<Mod3Table::Words> words;
    try {
      words =
          load_or_build_words(optimal_table_file(), (o.entries() + 15) / 16, builder, &p.report);
    } catch (const std::bad_alloc&) {
      throw std::runtime_error(
          "optimal table: not enough memory (loading it takes 4.9 GB, building it 7.4 GB); "
          "optimal mode still works without it (the command: --optimal-table off)");
    }
    if (words) {
      o.table.words = std::move(*words);
      p.table = std::move(o);
    }
  }
  if (report != nullptr) *report = p.report;
  return p.table ? &*p.table : nullptr;
}

}  // namespace bimanip::cube
