#include "cube/solver_tables.hpp"

#include <numeric>

#include "cube/coordinates.hpp"
#include "cube/flip_slice_classes.hpp"
#include "cube/phase1_table.hpp"
#include "cube/symmetry.hpp"

namespace bimanip::cube {
namespace {

std::vector<int> identity_columns(int n) {
  std::vector<int> c(static_cast<std::size_t>(n));
  std::iota(c.begin(), c.end(), 0);
  return c;
}

std::vector<int> phase2_columns_in_full_table() {
  return {kPhase2MoveList.begin(), kPhase2MoveList.end()};
}

}  // namespace

SolverTables SolverTables::build() {
  SolverTables t;
  t.twist_move = build_twist_move_table();
  t.flip_move = build_flip_move_table();
  t.slice_move = build_slice_move_table();
  t.corner_perm_move = build_corner_perm_move_table();
  t.ud_edge_perm_move = build_ud_edge_perm_move_table();
  t.slice_perm_move = build_slice_perm_move_table();
  t.twist_conj = build_twist_conj_table();
  t.slice_conj = build_slice_conj_table();
  t.slice_perm_conj = build_slice_perm_conj_table();
  t.corner_comb_move = build_corner_comb_move_table();
  t.ud_edge_comb_move = build_ud_edge_comb_move_table();
  t.corner_comb_conj = build_corner_comb_conj_table();
  t.ud_edge_comb_conj = build_ud_edge_comb_conj_table();
  t.flip_slice_classes = build_flip_slice_classes(t.slice_conj);
  t.corner_perm_classes = reduce_by_symmetry(build_corner_perm_conj_table(), kCornerPerms);
  t.ud_edge_perm_classes = reduce_by_symmetry(build_ud_edge_perm_conj_table(), kUdEdgePerms);

  const CoordMoves twist{&t.twist_move, kMoves, identity_columns(kMoves)};
  const CoordMoves corners_all{&t.corner_perm_move, kMoves, identity_columns(kMoves)};
  const CoordMoves corners_p2{&t.corner_perm_move, kMoves, phase2_columns_in_full_table()};
  const CoordMoves edges_p2{&t.ud_edge_perm_move, kPhase2Moves, identity_columns(kPhase2Moves)};
  // (combination, slice permutation) pairs as one coordinate.
  const MoveTable edge_comb_slice_move =
      combine_tables(t.ud_edge_comb_move, t.slice_perm_move, kSlicePerms, kPhase2Moves);
  const MoveTable edge_comb_slice_conj =
      combine_tables(t.ud_edge_comb_conj, t.slice_perm_conj, kSlicePerms, kSyms);
  const MoveTable corner_comb_slice_move =
      combine_tables(t.corner_comb_move, t.slice_perm_move, kSlicePerms, kPhase2Moves);
  const MoveTable corner_comb_slice_conj =
      combine_tables(t.corner_comb_conj, t.slice_perm_conj, kSlicePerms, kSyms);
  const CoordMoves edge_comb_slice{&edge_comb_slice_move, kPhase2Moves,
                                   identity_columns(kPhase2Moves)};
  const CoordMoves corner_comb_slice{&corner_comb_slice_move, kPhase2Moves,
                                     identity_columns(kPhase2Moves)};

  t.phase1 = build_phase1_table(t);
  t.corner_edge_comb =
      build_sym_prune_table(t.corner_perm_classes, corners_p2, kCombs * kSlicePerms,
                            edge_comb_slice, edge_comb_slice_conj);
  t.edge_corner_comb = build_sym_prune_table(t.ud_edge_perm_classes, edges_p2, kCombs * kSlicePerms,
                                             corner_comb_slice, corner_comb_slice_conj);
  t.corners =
      build_sym_prune_table(t.corner_perm_classes, corners_all, kTwists, twist, t.twist_conj);
  return t;
}

std::size_t SolverTables::total_bytes() const {
  std::size_t bytes = 0;
  for_each_table(*this, [&](std::string_view, const auto& v) { bytes += v.size() * sizeof(v[0]); });
  return bytes;
}

bool SolverTables::consistent() const {
  auto classes_ok = [](const SymClasses& c, std::size_t raw) {
    return c.raw_to_class.size() == raw && !c.rep.empty() && c.stabilizer.size() == c.rep.size();
  };
  const std::size_t fs = flip_slice_classes.rep.size();
  const std::size_t cp = corner_perm_classes.rep.size();
  const std::size_t ep = ud_edge_perm_classes.rep.size();
  return twist_move.size() == std::size_t{kTwists} * kMoves &&
         flip_move.size() == std::size_t{kFlips} * kMoves &&
         slice_move.size() == std::size_t{kSlices} * kMoves &&
         corner_perm_move.size() == std::size_t{kCornerPerms} * kMoves &&
         ud_edge_perm_move.size() == std::size_t{kUdEdgePerms} * kPhase2Moves &&
         slice_perm_move.size() == std::size_t{kSlicePerms} * kPhase2Moves &&
         twist_conj.size() == std::size_t{kTwists} * kSyms &&
         slice_conj.size() == std::size_t{kSlices} * kSyms &&
         slice_perm_conj.size() == std::size_t{kSlicePerms} * kSyms &&
         corner_comb_move.size() == std::size_t{kCombs} * kPhase2Moves &&
         ud_edge_comb_move.size() == std::size_t{kCombs} * kPhase2Moves &&
         corner_comb_conj.size() == std::size_t{kCombs} * kSyms &&
         ud_edge_comb_conj.size() == std::size_t{kCombs} * kSyms &&
         classes_ok(flip_slice_classes, kFlipSlices) &&
         classes_ok(corner_perm_classes, kCornerPerms) &&
         classes_ok(ud_edge_perm_classes, kUdEdgePerms) &&
         phase1.words.size() == (fs * kTwists + 31) / 32 &&
         corner_edge_comb.size() == cp * kCombs * kSlicePerms &&
         edge_corner_comb.size() == ep * kCombs * kSlicePerms && corners.size() == cp * kTwists;
}

}  // namespace bimanip::cube
