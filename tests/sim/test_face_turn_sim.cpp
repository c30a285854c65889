// The library's face turn on the MuJoCo cell: Reach, Grasp (holder f2, turner f1), Turn under
// position-force control and Release, through CellIo, with a base calibration error.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/library/face_turn.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;
using robot::GraspType;

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

SimConfig with_error(double mm, double deg) {
  SimConfig c;
  c.faults.base_error.arm = Arm::A2;
  c.faults.base_error.position_m = Eigen::Vector3d(mm / 1000, 0, 0);
  c.faults.base_error.rpy_rad = Eigen::Vector3d(0, 0, deg * std::numbers::pi / 180);
  return c;
}

// The R turn at home: arm1 holds L and M from -x (f2), arm2 grips R from +x (f1).
skill::library::FaceTurnRequest r_turn(double angle = std::numbers::pi / 2) {
  const Eigen::Isometry3d T = model().T_world_cube_home;
  skill::library::FaceTurnRequest r;
  r.turner = Arm::A2;
  r.holder = skill::library::diagonal_grasp(
      model(), T, {.type = GraspType::F2, .face = cube::Face::L, .roll = 0});
  r.turner_grasp = skill::library::diagonal_grasp(
      model(), T, {.type = GraspType::F1, .face = cube::Face::R, .roll = 3});
  r.axis_world = T.linear() * Eigen::Vector3d::UnitX();  // R's outward normal
  r.angle_rad = -angle;                                  // clockwise seen from outside R
  return r;
}

// Both arms start at their pre-approach poses (IK on the model's bases).
void place_arms(SimCell& cell, skill::library::CellIo& io,
                const skill::library::FaceTurnRequest& r) {
  for (Arm a : effector::kArms) {
    const skill::library::HandGrasp& g = a == r.turner ? r.turner_grasp : r.holder;
    const Eigen::Isometry3d pre = g.T_world_tool * Eigen::Translation3d(0, 0, -0.09);
    const auto q = io.controller(a).kinematics().inverse_nearest(io.T_world_base(a).inverse() * pre,
                                                                 effector::JointVector::Zero());
    ASSERT_TRUE(q.has_value());
    cell.set_joint_positions(a, *q);
  }
  // Settle at rest so that CellIo's F/T tare sees the steady gripper weight.
  for (int i = 0; i < 50; ++i) cell.step();
}

skill::library::CellIoConfig io_config(const SimCell& cell) {
  skill::library::CellIoConfig c;
  c.controller.payload = {cell.gripper_mass_kg(), Eigen::Vector3d(0, 0, 0.12)};
  return c;
}

TEST(FaceTurnSim, PositionForceTurnsRWithACalibrationError) {
  SimCell cell(model(), with_error(2.0, 0.5));
  skill::library::CellIo io(cell, model(), io_config(cell));
  const auto request = r_turn();
  place_arms(cell, io, request);
  const auto before = cell.cube_truth();
  const skill::library::FaceTurnResult r = skill::library::turn_face(io, request);
  ASSERT_EQ(r.status, skill::Status::Succeeded) << r.failure << "\n" << r.summary;
  cube::CubieCube expected = before.state;
  cube::apply_face_turn(expected, cube::Face::R, 1);
  const auto after = cell.cube_truth();
  EXPECT_EQ(after.completed_quarter_turns, before.completed_quarter_turns + 1);
  EXPECT_TRUE(after.state == expected);
  const auto closed =
      r.stats({skill::library::FaceTurnPhase::Grasp, skill::library::FaceTurnPhase::Turn});
  EXPECT_LT(closed.peak_force_n, 20.0);
  std::printf("closed chain: peak %.2f N rms %.2f N peak torque %.2f N m, %.2f s\n",
              closed.peak_force_n, closed.rms_force_n, closed.peak_torque_nm, r.samples.back().t_s);
  EXPECT_GT(closed.peak_torque_nm, 0.5);  // the turner did apply its torque
}

// A jammed start (the paper's Fig. 6): the turner's torque reaches the holder instead of turning
// the layer. Whatever the outcome, a success must mean the layer really turned.
TEST(FaceTurnSim, AJamIsNeverASilentSuccess) {
  SimConfig config = with_error(2.0, 0.5);
  config.cube.jammed_turns = 1;
  SimCell cell(model(), config);
  skill::library::CellIo io(cell, model(), io_config(cell));
  const auto request = r_turn();
  place_arms(cell, io, request);
  const skill::library::FaceTurnResult r = skill::library::turn_face(io, request);
  EXPECT_EQ(cell.cube_truth().jams, 1);
  std::printf("jam: %s, %d wiggles, %d quarter turns\n%s\n",
              std::string(skill::to_string(r.status)).c_str(), r.wiggles,
              cell.cube_truth().completed_quarter_turns, r.failure.c_str());
  EXPECT_GE(r.wiggles, 1);
  if (r.status == skill::Status::Succeeded) {
    EXPECT_EQ(cell.cube_truth().completed_quarter_turns, 1);
  } else {
    EXPECT_NE(r.failure.find("jam"), std::string::npos) << r.failure;
  }
  for (Arm a : effector::kArms) {  // either way both hands have let go
    EXPECT_GT(cell.read(a).gripper.width_m, 0.085) << effector::name(a);
    EXPECT_FALSE(cell.read(a).gripper.jaw_contact[0] || cell.read(a).gripper.jaw_contact[1]);
  }
}

// f2 goes two layers deep, f1 one: the jaw centre ends a layer (less nothing) further in.
TEST(FaceTurnSim, GraspTypeSetsTheInsertionDepth) {
  const auto& gm = model().arms[0].gripper;
  const double f1 = skill::library::grasp_insertion_m(GraspType::F1, model().cube_size_m, gm);
  const double f2 = skill::library::grasp_insertion_m(GraspType::F2, model().cube_size_m, gm);
  EXPECT_NEAR(f1, 0.057 / 3 - robot::kLayerClearanceM, 1e-12);
  EXPECT_NEAR(f2, 0.030, 1e-12);  // two layers less the clearance exceed the jaws' depth
  const Eigen::Isometry3d T = model().T_world_cube_home;
  const auto h1 = skill::library::flat_grasp(model(), T, GraspType::F1, Eigen::Vector3d::UnitX(),
                                             Eigen::Vector3d::UnitY());
  const auto h2 = skill::library::flat_grasp(model(), T, GraspType::F2, Eigen::Vector3d::UnitX(),
                                             Eigen::Vector3d::UnitY());
  EXPECT_NEAR(h2.T_world_tool.translation().x() - h1.T_world_tool.translation().x(), f2 - f1,
              1e-12);

  // On the sim: the holder's Grasp with insert ends that much deeper for f2 than for f1.
  auto depth_after_grasp = [&](GraspType type) {
    SimCell cell(model(), SimConfig{});
    skill::library::CellIo io(cell, model(), io_config(cell));
    auto request = r_turn();
    request.holder = skill::library::flat_grasp(model(), T, type, Eigen::Vector3d::UnitX(),
                                                Eigen::Vector3d::UnitY());
    place_arms(cell, io, request);
    io.initialize();
    const Eigen::Isometry3d at_face =
        request.holder.T_world_tool *
        Eigen::Translation3d(0, 0,
                             -skill::library::grasp_insertion_m(type, model().cube_size_m, gm));
    auto task =
        skill::sequence("holder", {skill::library::find_skill("reach").build(
                                       io, Arm::A1, skill::ParameterSet().set("goal", at_face)),
                                   skill::library::find_skill("grasp").build(
                                       io, Arm::A1,
                                       skill::ParameterSet()
                                           .set("grasp_type", std::string(robot::to_string(type)))
                                           .set("insert", true))});
    skill::Executor ex(task, &io);
    EXPECT_EQ(ex.run(20.0), skill::Status::Succeeded);
    EXPECT_TRUE(cell.read(Arm::A1).gripper.jaw_contact[0] &&
                cell.read(Arm::A1).gripper.jaw_contact[1]);
    return cell.T_world_tool(Arm::A1).translation().x();
  };
  EXPECT_NEAR(depth_after_grasp(GraspType::F2) - depth_after_grasp(GraspType::F1), f2 - f1, 0.002);
}

}  // namespace
}  // namespace bimanip::sim
