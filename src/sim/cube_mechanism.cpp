#include "sim/cube_mechanism.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/cube_geometry.hpp"
#include "sim/mjcf_names.hpp"

namespace bimanip::sim {
namespace {

constexpr double kQuarter = M_PI / 2;
constexpr double kLockTolerance = 0.035;   // rad: a free layer this close to a quarter locks
constexpr double kJamClearFraction = 0.3;  // a jam clears when the twist falls below this share
constexpr int kSettleSteps = 10;  // steps after a lock before the layer may break away again
// A free layer resting near a quarter position this long locks there: what broke it away was
// not a turn (a grip's squeeze, the click of the previous lock), or the turn has ended.
constexpr int kIdleSteps = 100;
constexpr double kIdleSpeed = 0.05;  // rad/s

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("cell MJCF has no element '" + name + "'");
  return id;
}

}  // namespace

CubeMechanism::CubeMechanism(mjModel* m, const CubeConfig& config, std::uint64_t seed)
    : m_(m), config_(config), rng_(seed) {
  core_body_ = id_of(m, mjOBJ_BODY, names::kCube);
  for (int f = 0; f < cube::kFaces; ++f) {
    const auto face = static_cast<cube::Face>(f);
    body_[f] = id_of(m, mjOBJ_BODY, names::rotor(face));
    const int joint = id_of(m, mjOBJ_JOINT, names::rotor_hinge(face));
    dof_[f] = m->jnt_dofadr[joint];
    qpos_[f] = m->jnt_qposadr[joint];
    eq_[f] = id_of(m, mjOBJ_EQUALITY, names::rotor_lock(face));
    box_[f] = id_of(m, mjOBJ_GEOM, names::rotor_box(face));
  }
  for (int a = 0; a < 3; ++a) middle_[a] = id_of(m, mjOBJ_GEOM, names::middle_box(a));
  for (std::size_t i = 0; i < cubie_grid().size(); ++i) {
    cubie_geoms_.push_back(id_of(m, mjOBJ_GEOM, names::cubie(static_cast<int>(i))));
  }
  for (int i = 0; i < kStickers; ++i)
    sticker_geoms_.push_back(id_of(m, mjOBJ_GEOM, names::sticker(i)));
  geom_lo_ = m->body_geomadr[core_body_];
  geom_hi_ = m->body_geomadr[body_[cube::kFaces - 1]] + m->body_geomnum[body_[cube::kFaces - 1]];
  axis_ = 2;                                // matches the generator's initial collision set
  for (int f = 0; f < cube::kFaces; ++f) {  // the generator paints the solved cube
    for (int k = 0; k < 4; ++k) base_rgba_[f][k] = m->geom_rgba[4 * sticker_geoms_[f * 9 + 4] + k];
  }
  paint();
}

bool CubeMechanism::is_cube_geom(int geom) const { return geom >= geom_lo_ && geom < geom_hi_; }

void CubeMechanism::before_step(mjData* d) const {
  for (int f = 0; f < cube::kFaces; ++f) d->qfrc_applied[dof_[f]] = 0.0;
  if (free_face_ >= 0) {
    const double theta = d->qpos[qpos_[free_face_]];
    d->qfrc_applied[dof_[free_face_]] = -config_.detent_torque_nm * std::sin(4.0 * theta);
  }
  if (twist_face_ >= 0) d->qfrc_applied[dof_[twist_face_]] += twist_nm_;
}

double CubeMechanism::lock_torque(const mjData* d, int face) const {
  for (int i = 0; i < d->ne; ++i) {
    if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == eq_[face])
      return std::abs(d->efc_force[i]);
  }
  return 0.0;
}

std::array<bool, 6> CubeMechanism::clamped_to_middle(const mjData* d) const {
  // Per body touching the cube (a jaw), which of the active axis's boxes it touches; two jaws
  // of one gripper share a parent body.
  constexpr int kMiddle = 6;
  std::vector<std::pair<int, int>> touches;  // (gripper body, box: face or kMiddle)
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (const auto& [cube_geom, other] :
         {std::pair{con.geom1, con.geom2}, {con.geom2, con.geom1}}) {
      if (!is_cube_geom(cube_geom) || is_cube_geom(other)) continue;
      const int holder = m_->body_parentid[m_->geom_bodyid[other]];
      if (holder == 0) continue;  // the post
      if (cube_geom == middle_[axis_]) touches.emplace_back(holder, kMiddle);
      for (int f = 0; f < cube::kFaces; ++f)
        if (cube_geom == box_[f]) touches.emplace_back(holder, f);
    }
  }
  std::array<bool, 6> clamped{};
  for (const auto& [body, box] : touches) {
    if (box == kMiddle) continue;
    for (const auto& [other_body, other_box] : touches)
      clamped[static_cast<std::size_t>(box)] =
          clamped[static_cast<std::size_t>(box)] || (other_body == body && other_box != box);
  }
  return clamped;
}

void CubeMechanism::after_step(mjData* d, int wanted_axis) {
  if (free_face_ >= 0) {
    const double theta = d->qpos[qpos_[free_face_]];
    const int quarters = static_cast<int>(std::lround(theta / kQuarter));
    const double error = theta - quarters * kQuarter;
    // A fast layer can cross a quarter position within one step: lock on the crossing too.
    const int crossed = static_cast<int>(std::floor(theta / kQuarter)) !=
                                static_cast<int>(std::floor(last_theta_ / kQuarter))
                            ? static_cast<int>(std::lround((theta + last_theta_) / 2 / kQuarter))
                            : 0;
    last_theta_ = theta;
    if (std::abs(error) > 3 * kLockTolerance) left_start_ = true;
    const bool near = std::abs(error) < 3 * kLockTolerance;
    idle_steps_ = near && std::abs(d->qvel[dof_[free_face_]]) < kIdleSpeed ? idle_steps_ + 1 : 0;
    // A gripper holding the layer together with the middle one locks it too. The order matters
    // (a crossing wins over the slow lock), so the two equal branches cannot merge.
    // NOLINTBEGIN(bugprone-branch-clone)
    if (idle_steps_ >= kIdleSteps ||
        (near && clamped_to_middle(d)[static_cast<std::size_t>(free_face_)])) {
      lock(d, free_face_, quarters);
    } else if (crossed != 0 && std::abs(theta - crossed * kQuarter) < kQuarter / 2) {
      lock(d, free_face_, crossed);
    } else if (std::abs(error) < kLockTolerance && (quarters != 0 || left_start_)) {
      lock(d, free_face_, quarters);
    }
    // NOLINTEND(bugprone-branch-clone)
    return;
  }
  if (settle_steps_ > 0) {
    --settle_steps_;
    return;
  }
  if (wanted_axis < 0 && twist_face_ >= 0)
    wanted_axis = axis_of(face_normal(static_cast<cube::Face>(twist_face_)));
  if (wanted_axis >= 0 && wanted_axis != axis_) set_axis(wanted_axis);
  const std::array<bool, 6> clamped = clamped_to_middle(d);
  for (int f = 0; f < cube::kFaces; ++f) {
    if (axis_of(face_normal(static_cast<cube::Face>(f))) != axis_) continue;
    if (clamped[static_cast<std::size_t>(f)]) continue;
    const double tau = lock_torque(d, f);
    if (jammed_[f]) {
      if (tau < kJamClearFraction * config_.breakaway_torque_nm)
        jammed_[f] = false;
      else if (tau > config_.jam_breakaway_factor * config_.breakaway_torque_nm) {
        unlock(f);
        return;
      }
      continue;
    }
    if (tau <= config_.breakaway_torque_nm) continue;
    const bool forced = jams_ < config_.jammed_turns;
    if (forced ||
        std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < config_.jam_probability) {
      jammed_[f] = true;
      ++jams_;
      continue;
    }
    unlock(f);
    return;
  }
}

void CubeMechanism::unlock(int face) {
  jammed_[face] = false;
  free_face_ = face;
  left_start_ = false;
  idle_steps_ = 0;
  last_theta_ = 0.0;
  m_->eq_active[eq_[face]] = 0;
  assign_layer_visuals(face);
}

void CubeMechanism::lock(mjData* d, int face, int quarters) {
  d->qpos[qpos_[face]] -= quarters * kQuarter;  // the layer box is square: contacts survive
  d->qvel[dof_[face]] = 0.0;  // the click into the detent absorbs the layer's spin
  settle_steps_ = kSettleSteps;
  m_->eq_active[eq_[face]] = 1;
  free_face_ = -1;
  assign_layer_visuals(-1);
  const int clockwise = ((-quarters) % 4 + 4) % 4;  // +theta is counter-clockwise seen from outside
  if (clockwise != 0) {
    apply_turn({static_cast<cube::Face>(face), static_cast<std::uint8_t>(clockwise)});
    quarter_turns_ += std::abs(quarters);
  }
}

void CubeMechanism::apply_turn(cube::FaceTurn turn) {
  cube::apply(state_, turn);
  stickers_.turn(turn);
  paint();
}

void CubeMechanism::set_axis(int axis) {
  auto enable = [&](int geom, bool on) {
    m_->geom_contype[geom] = on ? names::kCubeBit : 0;
    m_->geom_conaffinity[geom] = on ? (names::kJawBit | names::kStaticBit) : 0;
  };
  for (int f = 0; f < cube::kFaces; ++f)
    enable(box_[f], axis_of(face_normal(static_cast<cube::Face>(f))) == axis);
  for (int a = 0; a < 3; ++a) enable(middle_[a], a == axis);
  axis_ = axis;
}

// Visual geoms of the turning layer ride on its rotor; all rotors sit at angle 0 while
// locked, so a geom's pose is the same in the core's and in any rotor's frame.
void CubeMechanism::assign_layer_visuals(int face) {
  const Eigen::Vector3i n =
      face >= 0 ? face_normal(static_cast<cube::Face>(face)) : Eigen::Vector3i::Zero();
  const int rotor = face >= 0 ? body_[face] : core_body_;
  const auto& grid = cubie_grid();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    m_->geom_bodyid[cubie_geoms_[i]] = (face >= 0 && grid[i].dot(n) == 1) ? rotor : core_body_;
  }
  for (int i = 0; i < kStickers; ++i) {
    m_->geom_bodyid[sticker_geoms_[i]] =
        (face >= 0 && sticker_place(i).cubie.dot(n) == 1) ? rotor : core_body_;
  }
}

void CubeMechanism::paint() {
  for (int i = 0; i < kStickers; ++i) {
    const auto& rgba = base_rgba_[static_cast<int>(stickers_.colour(i))];
    for (int k = 0; k < 4; ++k) m_->geom_rgba[4 * sticker_geoms_[i] + k] = rgba[k];
  }
}

}  // namespace bimanip::sim
