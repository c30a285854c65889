// The cube's layers: break-away, quarter-turn locking, state advance, blocking, jams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "bimanip/sim/sim_cell.hpp"
#include "cell_fixture.hpp"
#include "kociemba_facelets.hpp"

namespace bimanip::sim {
namespace {

using cube::Face;

constexpr int U = static_cast<int>(Face::U);
constexpr int R = static_cast<int>(Face::R);

// The core is pinned by the test hook in mid-air: a pedestal would block layers turning about
// a horizontal axis (as a table does).
SimConfig floating_cube() {
  SimConfig config;
  config.cube.on_pedestal = false;
  return config;
}

// Steps until `done` or `seconds` of sim time; returns whether `done` happened.
template <typename Done>
bool run_until(SimCell& cell, double seconds, Done done) {
  const int n = static_cast<int>(seconds / cell.servo_period_s());
  for (int i = 0; i < n; ++i) {
    cell.step();
    if (done()) return true;
  }
  return false;
}

TEST(CubeMechanism, TorqueBelowBreakAwayDoesNotTurn) {
  SimCell cell(test::irp6_like_cell(), floating_cube());
  cell.debug_twist_layer(Face::U, -0.5);  // break-away is 0.6 N m
  EXPECT_FALSE(run_until(cell, 0.3, [&] { return cell.cube_truth().turning_face >= 0; }));
  EXPECT_LT(std::abs(cell.cube_truth().layer_angle_rad[U]), 0.005);
}

TEST(CubeMechanism, TorqueAboveBreakAwayTurnsAQuarterAndAdvancesTheState) {
  SimCell cell(test::irp6_like_cell(), floating_cube());
  cell.debug_twist_layer(Face::U, -0.8);  // negative about the outward normal: clockwise
  ASSERT_TRUE(run_until(cell, 1.0, [&] { return cell.cube_truth().completed_quarter_turns == 1; }));
  cell.debug_twist_layer(Face::U, 0.0);
  run_until(cell, 0.2, [] { return false; });
  const CubeTruth t = cell.cube_truth();
  cube::CubieCube expected;
  cube::apply_face_turn(expected, Face::U, 1);
  EXPECT_EQ(t.state, expected);
  EXPECT_EQ(t.shown_facelets, test::kociemba_facelets(expected));
  EXPECT_EQ(t.turning_face, -1);
  EXPECT_EQ(t.completed_quarter_turns, 1);
  for (int f = 0; f < cube::kFaces; ++f) EXPECT_LT(std::abs(t.layer_angle_rad[f]), 0.01) << f;
}

TEST(CubeMechanism, CounterClockwiseTorqueTurnsPrime) {
  SimCell cell(test::irp6_like_cell(), floating_cube());
  cell.debug_twist_layer(Face::R, 0.8);
  ASSERT_TRUE(run_until(cell, 1.0, [&] { return cell.cube_truth().completed_quarter_turns == 1; }));
  cube::CubieCube expected;
  cube::apply_face_turn(expected, Face::R, 3);
  EXPECT_EQ(cell.cube_truth().state, expected);
}

TEST(CubeMechanism, PerpendicularLayerStaysLockedWhileALayerIsMisaligned) {
  SimCell cell(test::irp6_like_cell(), floating_cube());
  cell.debug_twist_layer(Face::U, -0.8);
  ASSERT_TRUE(run_until(cell, 1.0, [&] { return cell.cube_truth().layer_angle_rad[U] < -0.5; }));
  // U is 30 degrees off; twist R hard while U drifts back under its detent.
  cell.debug_twist_layer(Face::R, 2.0);
  int misaligned_steps = 0;
  run_until(cell, 1.0, [&] {
    const CubeTruth t = cell.cube_truth();
    if (t.turning_face == U) {
      ++misaligned_steps;
      EXPECT_LT(std::abs(t.layer_angle_rad[R]), 0.005);
    }
    return t.turning_face != U;
  });
  EXPECT_GT(misaligned_steps, 20);
  EXPECT_EQ(cell.cube_truth().completed_quarter_turns, 0);
  // Once U is back in line, R is free to turn.
  EXPECT_TRUE(run_until(cell, 1.0, [&] { return cell.cube_truth().completed_quarter_turns == 1; }));
  cube::CubieCube expected;
  cube::apply_face_turn(expected, Face::R, 3);
  EXPECT_EQ(cell.cube_truth().state, expected);
}

TEST(CubeMechanism, AJamHoldsTheLayerAboveBreakAway) {
  SimConfig config = floating_cube();
  config.cube.jam_probability = 1.0;
  SimCell cell(test::irp6_like_cell(), config);
  cell.debug_twist_layer(Face::U, -1.2);  // twice the break-away, below the jam's 6x
  EXPECT_FALSE(run_until(cell, 0.5, [&] { return cell.cube_truth().turning_face >= 0; }));
  EXPECT_LT(std::abs(cell.cube_truth().layer_angle_rad[U]), 0.005);
  EXPECT_GE(cell.cube_truth().jams, 1);
  cell.debug_twist_layer(Face::U, -4.0);  // forcing through the jam
  EXPECT_TRUE(run_until(cell, 1.0, [&] { return cell.cube_truth().completed_quarter_turns == 1; }));
}

// Twists U above break-away (below a jam's 6x) `starts` times and lets go in between: 'J' where
// the start jammed (the layer held, the jam clears on letting go), '-' where the layer broke away
// (it completes its quarter turn within the 50 ms). The checks make each start one draw.
std::string jam_pattern(std::uint64_t seed, double jam_probability, int starts) {
  SimConfig config = floating_cube();
  config.seed = seed;
  config.cube.jam_probability = jam_probability;
  SimCell cell(test::irp6_like_cell(), config);
  std::string pattern;
  for (int start = 0; start < starts; ++start) {
    const CubeTruth before = cell.cube_truth();
    cell.debug_twist_layer(Face::U, -0.8);
    bool broke_away = false;
    run_until(cell, 0.05, [&] {
      broke_away = broke_away || cell.cube_truth().turning_face == U;
      return false;
    });
    const int jams = cell.cube_truth().jams - before.jams;
    const int quarters = cell.cube_truth().completed_quarter_turns - before.completed_quarter_turns;
    EXPECT_TRUE((jams == 1 && !broke_away && quarters == 0) ||
                (jams == 0 && broke_away && quarters == 1))
        << "start " << start << ": " << jams << " jams, broke away " << broke_away << ", "
        << quarters << " quarter turns";
    pattern += jams > 0 ? 'J' : '-';
    cell.debug_twist_layer(Face::U, 0.0);
    run_until(cell, 0.6, [] { return false; });
    EXPECT_EQ(cell.cube_truth().turning_face, -1) << "start " << start << ": not locked again";
  }
  return pattern;
}

// `count` of `n` draws at probability `p` is within 4 standard deviations of the mean.
void expect_binomial(std::ptrdiff_t count, int n, double p) {
  const double mean = n * p, bound = 4.0 * std::sqrt(n * p * (1.0 - p));
  EXPECT_GE(static_cast<double>(count), mean - bound) << n << " draws at " << p;
  EXPECT_LE(static_cast<double>(count), mean + bound) << n << " draws at " << p;
}

std::ptrdiff_t jams_in(const std::string& pattern) {
  return std::count(pattern.begin(), pattern.end(), 'J');
}

// Measured: seeds 3 and 4 at 0.5 jam 22 and 21 of 40 starts; seed 5 at 0.25, 24 of 80 (the
// bounds: 22-58 of 80 and 5-35 of 80).
TEST(CubeMechanism, JamsAreSeeded) {
  constexpr int kStarts = 40;
  const std::string a = jam_pattern(3, 0.5, kStarts);
  EXPECT_EQ(jam_pattern(3, 0.5, kStarts), a);
  // Two seeds agree on 40 fair draws with probability 2^-40.
  const std::string b = jam_pattern(4, 0.5, kStarts);
  EXPECT_NE(b, a);
  expect_binomial(jams_in(a) + jams_in(b), 2 * kStarts, 0.5);
  expect_binomial(jams_in(jam_pattern(5, 0.25, 2 * kStarts)), 2 * kStarts, 0.25);
}

TEST(CubeMechanism, ScrambleShowsTheScrambledState) {
  SimCell cell(test::irp6_like_cell(), floating_cube());
  const cube::FaceTurn scramble[] = {{Face::R, 1}, {Face::U, 2}, {Face::F, 3}};
  cell.scramble(scramble);
  cube::CubieCube expected;
  for (const auto& t : scramble) cube::apply(expected, t);
  EXPECT_EQ(cell.cube_truth().state, expected);
  EXPECT_EQ(cell.cube_truth().shown_facelets, test::kociemba_facelets(expected));
}

}  // namespace
}  // namespace bimanip::sim

namespace bimanip::sim {
namespace {

// The cube turned about the tool's approach so that the jaws close along a face diagonal.
Eigen::Matrix3d diagonal_turn() {
  return Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Arm 1 at q0 squeezes the cube at 30 N for 0.3 s while the core is pinned; returns the command.
effector::ArmCommand close_on_pinned_cube(SimCell& cell, const test::Joints& q0) {
  cell.set_joint_positions(effector::Arm::A1, q0);
  cell.debug_twist_layer(Face::D, 0.0, /*hold_core=*/true);
  effector::ArmCommand cmd;
  cmd.position = q0;
  cmd.gripper_width_m = 0.04;
  cmd.gripper_max_force_n = 30.0;
  cell.write(effector::Arm::A1, cmd);
  run_until(cell, 0.3, [] { return false; });
  return cmd;
}

// The physical path: the gripper pinches the layer nearest to it and the wrist rolls a quarter
// turn while the core is pinned; only friction at the pads drives the layer. Returns the
// cube afterwards and the peak wrist torque about the approach axis.
std::pair<CubeTruth, double> roll_gripped_layer(double friction_scale) {
  const robot::CellModel model = test::irp6_like_cell();
  SimConfig config = floating_cube();
  config.faults.gripper.friction_scale = friction_scale;
  const test::Joints q0 = test::horizontal_tool_pose();
  Eigen::Isometry3d T_world_cube = model.T_world_base[0] * test::chain_fk(model.arms[0], q0);
  // Cube z = tool z, turned 45 degrees about it so the jaws close along a face diagonal; shifted
  // along the approach as an f1 grasp of D (robot/grasp.hpp): the jaws hold D alone.
  const double s = model.cube_size_m;
  const double depth = model.arms[0].gripper.jaw_depth_m;
  T_world_cube.translation() +=
      T_world_cube.linear().col(2) * (s / 2 - (s / 3 - 0.002) + depth / 2);
  T_world_cube.linear() = T_world_cube.linear() * diagonal_turn();
  config.cube.T_world_cube = T_world_cube;
  SimCell cell(model, config);
  effector::ArmCommand cmd = close_on_pinned_cube(cell, q0);
  EXPECT_TRUE(cell.read(effector::Arm::A1).gripper.jaw_contact[0]);
  // Roll joint 6 (about the approach, i.e. about -D's normal) by +90 deg in 1 s: a clockwise D.
  const double duration = 1.0;
  double peak_twist = 0.0;
  const int n = static_cast<int>(duration / cell.servo_period_s());
  for (int i = 1; i <= n + 200; ++i) {
    const double s = std::min(1.0, i / static_cast<double>(n));
    cmd.position[5] = q0[5] + s * M_PI / 2;
    cmd.velocity[5] = i <= n ? M_PI / 2 / duration : 0.0;
    cell.write(effector::Arm::A1, cmd);
    cell.step();
    peak_twist = std::max(peak_twist, std::abs(cell.read(effector::Arm::A1).wrist.torque.z()));
  }
  return {cell.cube_truth(), peak_twist};
}

TEST(CubeMechanism, AGrippedLayerFollowsTheWristRoll) {
  const auto [t, peak_twist] = roll_gripped_layer(1.0);
  cube::CubieCube expected;
  cube::apply_face_turn(expected, Face::D, 1);
  EXPECT_EQ(t.completed_quarter_turns, 1);
  EXPECT_EQ(t.state, expected);
  EXPECT_EQ(t.shown_facelets, test::kociemba_facelets(expected));
  EXPECT_GT(peak_twist, SimConfig{}.cube.breakaway_torque_nm);  // the wrist felt the break-away
}

// The slip fault: the cube hangs in a closed gripper by friction alone (no pedestal, the jaws
// pointing down so that its weight pulls along the grooves) and falls out when the pads'
// friction is scaled down. (Across the grooves, and twisting a layer, the grooves hold the
// cube's edges by shape: no slip test there.)
double drop_in_grip(double friction_scale) {
  const robot::CellModel model = test::irp6_like_cell();
  SimConfig config = floating_cube();
  config.faults.gripper.friction_scale = friction_scale;
  test::Joints q0 = test::horizontal_tool_pose();
  q0[4] += M_PI / 2;  // wrist pitch: the approach points down
  config.cube.T_world_cube = model.T_world_base[0] * test::chain_fk(model.arms[0], q0);
  config.cube.T_world_cube->linear() = config.cube.T_world_cube->linear() * diagonal_turn();
  SimCell cell(model, config);
  close_on_pinned_cube(cell, q0);
  const double z0 = cell.cube_truth().T_world_cube.translation().z();
  cell.debug_twist_layer(Face::U, 0.0, /*hold_core=*/false);
  run_until(cell, 0.3, [] { return false; });
  return z0 - cell.cube_truth().T_world_cube.translation().z();
}

TEST(CubeMechanism, ReducedPadFrictionLetsTheCubeSlipOut) {
  EXPECT_LT(drop_in_grip(1.0), 0.002);
  EXPECT_GT(drop_in_grip(0.005), 0.05);
}

}  // namespace
}  // namespace bimanip::sim
