#include "bimanip/task/planning_cell.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "bimanip/task/cube_orientation.hpp"
#include "bimanip/task/turn_graph.hpp"
#include "bimanip/task/turn_option.hpp"

namespace bimanip::task {
namespace {

// A larger joint change between the grasp and its pre-grasp pose means another IK branch (the
// executor's straight approach would swing the wrist round next to the cube).
constexpr double kMaxPreGraspJumpRad = 0.5;

// Whether the pre-grasp pose of a grasp at `q` is reachable near q; else why not.
bool pre_grasp_ok(const GraspOracle& oracle, Arm arm, const Eigen::Isometry3d& T_world_tool,
                  const JointVector& q, double offset_m, std::string* why) {
  if (offset_m <= 0.0) return true;
  const auto pre = oracle.nearest(arm, T_world_tool * Eigen::Translation3d(0, 0, -offset_m), q);
  if (pre && (*pre - q).cwiseAbs().maxCoeff() <= kMaxPreGraspJumpRad) return true;
  if (why != nullptr && why->empty())
    *why = pre ? "the pre-grasp pose is on another joint solution"
               : "the pre-grasp pose " + std::to_string(offset_m) +
                     " m back is outside the joint limits";
  return false;
}

}  // namespace

PlanningCell::PlanningCell(const GraspOracle& oracle, MotionTimeModel motion, CellLayout layout)
    : oracle_(&oracle), motion_(std::move(motion)), layout_(std::move(layout)) {
  if (layout_.cube_sites.empty())
    throw std::invalid_argument("planner cell: at least one cube site is needed");
  if (!(layout_.geometry.cube_size_m > 0.0))
    throw std::invalid_argument("planner cell: cube size must be positive");
  if (layout_.start_orientation < -1 || layout_.start_orientation >= kOrientations)
    throw std::invalid_argument("planner cell: start orientation must be 0..23 or -1 (any)");

  for (int gi = 0; gi < kGrasps; ++gi)
    tool_frames_[static_cast<std::size_t>(gi)] =
        T_cube_tool(grasp_from_index(gi), layout_.geometry);
  by_slot_.resize(kArms.size() * static_cast<std::size_t>(placements() * kGrasps));
  slot_failure_.resize(by_slot_.size());
  for (const Arm arm : kArms) {
    for (int p = 0; p < placements(); ++p) {
      for (int gi = 0; gi < kGrasps; ++gi) {
        const GraspId g = grasp_from_index(gi);
        const std::size_t s = slot(arm, p, g);
        const Eigen::Isometry3d T = T_world_tool(p, g);
        std::string pre_failure;
        for (const JointVector& q : oracle.solutions(arm, T, &slot_failure_[s])) {
          if (!pre_grasp_ok(oracle, arm, T, q, layout_.pre_grasp_offset_m, &pre_failure)) continue;
          by_slot_[s].push_back(static_cast<int>(states_.size()));
          states_.push_back(ArmState{arm, p, g, q});
        }
        if (by_slot_[s].empty() && slot_failure_[s].empty()) slot_failure_[s] = pre_failure;
      }
    }
  }
  // States are stored arm by arm; tabulate each arm's motion times if the table stays small.
  arm_begin_ = {0, 0};
  arm_end_ = {0, state_count()};
  for (int id = 0; id < state_count(); ++id)
    if (state(id).arm == Arm::A1) arm_end_[Arm::A1] = arm_begin_[Arm::A2] = id + 1;
  constexpr std::size_t kMaxTable = 40'000'000;
  std::size_t total = 0;
  for (const Arm a : kArms) {
    const auto n = static_cast<std::size_t>(arm_end_[a] - arm_begin_[a]);
    motion_offset_[a] = total;
    total += n * n;
  }
  if (total <= kMaxTable) {
    motion_table_.resize(total);
    for (const Arm a : kArms)
      for (int i = arm_begin_[a]; i < arm_end_[a]; ++i)
        for (int j = arm_begin_[a]; j < arm_end_[a]; ++j)
          motion_table_[motion_offset_[a] +
                        static_cast<std::size_t>(i - arm_begin_[a]) *
                            static_cast<std::size_t>(arm_end_[a] - arm_begin_[a]) +
                        static_cast<std::size_t>(j - arm_begin_[a])] =
              static_cast<float>(motion_.joint_motion_s(a, state(i).q, state(j).q));
  }
  conflict_.resize(kGrasps * kGrasps);
  for (int a = 0; a < kGrasps; ++a)
    for (int b = 0; b < kGrasps; ++b)
      conflict_[pair_index(a, b)] = jaws_conflict(grasp_from_index(a), grasp_from_index(b));
  clear_cache_.assign(static_cast<std::size_t>(arm_end_[Arm::A1]) *
                          static_cast<std::size_t>(arm_end_[Arm::A2] - arm_begin_[Arm::A2]),
                      0);
  for (const Arm holder : kArms) {
    stations_[holder].resize(kGrasps * kGrasps);
    for (int p = 0; p < placements(); ++p)
      for (int gh = 0; gh < kGrasps; ++gh)
        for (int go = 0; go < kGrasps; ++go)
          if (!states(holder, p, grasp_from_index(gh)).empty() &&
              !states(other(holder), p, grasp_from_index(go)).empty())
            stations_[holder][pair_index(gh, go)].push_back(p);
  }
  turn_end_.resize(states_.size() * 4);
  turn_known_.resize(states_.size() * 4, false);
  for (int f = 0; f < cube::kFaces; ++f) {
    const auto face = static_cast<cube::Face>(f);
    for (int p = 0; p < placements(); ++p) {
      if (!layout_.cube_sites[static_cast<std::size_t>(Placement::from_index(p).position)].turns)
        continue;
      for (const Arm f1_arm : kArms) {
        for (int r1 = 0; r1 < 4; ++r1) {
          for (int r2 = 0; r2 < 4; ++r2) {
            const GraspId g1{.type = robot::GraspType::F1, .face = face, .roll = r1};
            const GraspId g2{.type = robot::GraspType::F2, .face = opposite(face), .roll = r2};
            for (int s1 : states(f1_arm, p, g1)) {
              for (int s2 : states(other(f1_arm), p, g2)) {
                if (!compatible(s1, s2)) continue;
                CellConfig c{p, {}};
                c.state[f1_arm] = s1;
                c.state[other(f1_arm)] = s2;
                turn_ready_[static_cast<std::size_t>(f)].push_back(c);
              }
            }
          }
        }
      }
    }
  }
}

PlanningCell::~PlanningCell() = default;

const TurnGraph& PlanningCell::graph() const {
  if (!graph_) graph_ = std::make_unique<TurnGraph>(*this);
  return *graph_;
}

std::size_t PlanningCell::slot(Arm arm, int placement, const GraspId& g) const {
  return static_cast<std::size_t>((index(arm) * placements() + placement) * kGrasps +
                                  grasp_index(g));
}

bool PlanningCell::supported(int placement) const {
  return layout_.cube_sites.at(static_cast<std::size_t>(Placement::from_index(placement).position))
      .supported;
}

Eigen::Isometry3d PlanningCell::T_world_cube(int placement) const {
  const Placement p = Placement::from_index(placement);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const CubeSite& site = layout_.cube_sites.at(static_cast<std::size_t>(p.position));
  T.linear() = site.rotation * orientation_matrix(p.orientation);
  T.translation() = site.position;
  return T;
}

Eigen::Isometry3d PlanningCell::T_world_tool(int placement, const GraspId& g) const {
  return T_world_cube(placement) * tool_frames_[static_cast<std::size_t>(grasp_index(g))];
}

const std::vector<int>& PlanningCell::states(Arm arm, int placement, const GraspId& g) const {
  return by_slot_.at(slot(arm, placement, g));
}

int PlanningCell::find_state(Arm arm, int placement, const GraspId& g, const JointVector& q) const {
  for (int id : states(arm, placement, g))
    if ((state(id).q - q).cwiseAbs().maxCoeff() < 1e-3) return id;
  return -1;
}

const std::vector<CellConfig>& PlanningCell::turn_ready(cube::Face face) const {
  return turn_ready_.at(static_cast<std::size_t>(face));
}

bool PlanningCell::compatible(int a, int b) const {
  if (conflict(a, b)) return false;
  if (state(a).arm == Arm::A2) std::swap(a, b);
  const std::size_t k = static_cast<std::size_t>(a) *
                            static_cast<std::size_t>(arm_end_[Arm::A2] - arm_begin_[Arm::A2]) +
                        static_cast<std::size_t>(b - arm_begin_[Arm::A2]);
  if (clear_cache_[k] == 0)
    clear_cache_[k] = oracle_->arms_clear(state(a).q, state(b).q, nullptr) ? 1 : -1;
  return clear_cache_[k] > 0;
}

double PlanningCell::motion_s(int from, int to) const {
  const ArmState& a = state(from);
  if (motion_table_.empty()) return motion_.joint_motion_s(a.arm, a.q, state(to).q);
  const Arm arm = a.arm;
  const auto n = static_cast<std::size_t>(arm_end_[arm] - arm_begin_[arm]);
  return motion_table_[motion_offset_[arm] + static_cast<std::size_t>(from - arm_begin_[arm]) * n +
                       static_cast<std::size_t>(to - arm_begin_[arm])];
}

const std::optional<JointVector>& PlanningCell::wrist_turn_end(int id, int signed_quarters) const {
  const int code = signed_quarters == 1    ? 0
                   : signed_quarters == -1 ? 1
                   : signed_quarters == 2  ? 2
                                           : 3;
  const auto k = static_cast<std::size_t>(id * 4 + code);
  if (!turn_known_.at(k)) {
    turn_end_[k] =
        follow_wrist_turn(*oracle_, state(id).arm, state(id).q, signed_quarters * M_PI / 2.0);
    turn_known_[k] = true;
  }
  return turn_end_[k];
}

std::string PlanningCell::why_not_turnable(cube::Face face) const {
  if (!turn_ready(face).empty()) return {};
  // Report the home placement's reasons for both arms and both grasp types: the usual cause.
  std::map<std::string, int> reasons;
  for (const Arm arm : kArms)
    for (int r = 0; r < 4; ++r)
      for (const GraspId g :
           {GraspId{.type = robot::GraspType::F1, .face = face, .roll = r},
            GraspId{.type = robot::GraspType::F2, .face = opposite(face), .roll = r}}) {
        const std::string& why = slot_failure_[slot(arm, start_placement(), g)];
        if (!why.empty())
          ++reasons[std::string(effector::name(arm)) + " " + grasp_name(g) + ": " + why];
      }
  std::string out =
      std::string("no placement lets both arms grasp face ") + cube::face_letter(face);
  int shown = 0;
  for (const auto& [why, n] : reasons) {
    if (shown++ == 3) break;
    out += "; " + why;
  }
  return out;
}

}  // namespace bimanip::task
