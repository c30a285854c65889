#pragma once
// The Rubik's cube's internal mechanism on top of MuJoCo (private to sim/). Six layer rotors
// hinge on the core; each is locked by a joint equality. A locked layer on the active axis
// breaks away when its lock carries more than the break-away torque (unless the turn jams),
// turns against dry friction and a -k sin(4 theta) detent, and locks again at the next quarter
// position, where the rotor is snapped back by a multiple of 90 degrees, the discrete state
// advances and the sticker colours are re-assigned. Only one layer is free at a time, so a
// perpendicular layer cannot turn while another is misaligned, and a layer one gripper holds
// together with the middle layer does not break away. Collision uses one box per
// layer of the active axis plus the core's middle slab; the axis changes only when all layers
// are locked.

#include <mujoco/mujoco.h>

#include <array>
#include <random>
#include <vector>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/sim/sim_config.hpp"
#include "sim/sticker_cube.hpp"

namespace bimanip::sim {

class CubeMechanism {
 public:
  CubeMechanism(mjModel* m, const CubeConfig& config, std::uint64_t seed);

  // Adds the detent torque of the free layer (and any test twist) to qfrc_applied.
  void before_step(mjData* d) const;
  // Reads the lock torques of this step and locks/unlocks layers. `wanted_axis` (0..2, or -1)
  // is the cube axis the grippers hold the cube along; it is adopted when all layers are locked.
  void after_step(mjData* d, int wanted_axis);

  void apply_turn(cube::FaceTurn turn);  // instant, for scrambles
  void set_test_twist(cube::Face face, double torque_nm) {
    twist_face_ = static_cast<int>(face);
    twist_nm_ = torque_nm;
  }

  [[nodiscard]] const cube::CubieCube& state() const { return state_; }
  [[nodiscard]] const StickerCube& stickers() const { return stickers_; }
  [[nodiscard]] double layer_angle(const mjData* d, int face) const { return d->qpos[qpos_[face]]; }
  [[nodiscard]] int free_face() const { return free_face_; }
  [[nodiscard]] int active_axis() const { return axis_; }
  [[nodiscard]] int quarter_turns() const { return quarter_turns_; }
  [[nodiscard]] int jams() const { return jams_; }
  [[nodiscard]] int core_body() const { return core_body_; }
  [[nodiscard]] bool is_cube_geom(int geom) const;

 private:
  [[nodiscard]] double lock_torque(const mjData* d, int face) const;
  // Layers some gripper holds together with another layer of the active axis: the middle one
  // (f2), or the opposite one across it (jaws on a face diagonal of another axis pinch a corner
  // of each). Its jaws keep them from turning, so the load on the lock between them is no turn.
  [[nodiscard]] std::array<bool, 6> clamped_to_middle(const mjData* d) const;
  void unlock(int face);
  void lock(mjData* d, int face, int quarters);  // quarters: multiples of +90 deg the layer turned
  void set_axis(int axis);
  void assign_layer_visuals(int face);  // face -1: all visuals back on the core
  void paint();

  mjModel* m_;
  CubeConfig config_;
  std::mt19937_64 rng_;
  int core_body_ = -1;
  std::array<int, 6> body_{}, dof_{}, qpos_{}, eq_{}, box_{};
  std::array<int, 3> middle_{};
  std::array<bool, 6> jammed_{};
  std::vector<int> cubie_geoms_, sticker_geoms_;
  std::array<std::array<float, 4>, 6> base_rgba_{};  // each face's sticker colour
  int geom_lo_ = 0, geom_hi_ = 0;                    // the cube's geoms are one contiguous range
  int free_face_ = -1;
  bool left_start_ = false;  // the free layer has moved away from its start angle
  int idle_steps_ = 0;       // steps the free layer has rested near a quarter position
  double last_theta_ = 0.0;
  int settle_steps_ = 0;  // a freshly locked layer settles before it may break away again  // the
                          // free layer's angle one step ago
  int axis_ = 2;
  int twist_face_ = -1;
  double twist_nm_ = 0.0;
  int quarter_turns_ = 0;
  int jams_ = 0;
  cube::CubieCube state_;
  StickerCube stickers_;
};

}  // namespace bimanip::sim
