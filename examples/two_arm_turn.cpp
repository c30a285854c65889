// Builds a two-arm task from library skills and runs it on the test plant: localize the cube,
// both arms reach their grasp poses (a barrier: both must arrive), both grasp (arm2 compliant,
// as it closes the kinematic chain), arm2 turns the face a quarter with a torque set-point
// (the plant jams the first try, so the wiggle-and-retry recovery shows), arm2 releases.
// Prints the automaton's summary, the trace summary and the outcome.
#include <cstdio>
#include <iostream>

#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/export.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

using namespace bimanip;
using effector::Arm;

int main() {
  const robot::CellModel cell = robot::load_cell_model(robot::default_cell_path());
  plant::PlantConfig cfg;
  cfg.jammed_turns = 1;  // the paper's Fig. 6: the face is jammed when the turn starts
  plant::PlantCell plant(cell, cfg);
  skill::library::CellIoConfig io_cfg;
  io_cfg.controller.payload = {cfg.gripper_mass_kg, cfg.gripper_com_sensor};
  io_cfg.controller.position_force.max_offset_rad = 3.5;
  skill::library::CellIo io(plant, cell, io_cfg);
  skill::library::RedBlobLocalizer localizer(
      cell.T_world_cube_home.translation().z() + 0.5 * cell.cube_size_m, cell.cube_size_m);
  io.set_localizer(&localizer);

  // Start both arms 15 cm back from their grasp poses.
  for (Arm arm : effector::kArms) {
    const Eigen::Isometry3d T =
        skill::library::grasp_pose(cell, arm, cell.T_world_cube_home, 0.0095) *
        Eigen::Translation3d(0, 0, -0.15);
    const auto q = plant.kinematics(arm).inverse_nearest(
        cell.T_world_base[index(arm)].inverse() * T, effector::JointVector::Zero());
    if (!q) {
      std::cerr << "error: " << effector::name(arm) << " cannot reach its start pose\n";
      return 1;
    }
    plant.set_joint_positions(arm, *q);
  }

  const auto build = [&](const std::string& name, Arm arm, const skill::ParameterSet& p = {}) {
    return skill::library::find_skill(name).build(io, arm, p);
  };
  const auto reach = [&](Arm arm) {
    // The grasp pose in the cube frame: Reach composes it with the pose Localize found.
    const Eigen::Isometry3d goal_cube =
        cell.T_world_cube_home.inverse() *
        skill::library::grasp_pose(cell, arm, cell.T_world_cube_home, 0.0095);
    return build("reach", arm,
                 skill::ParameterSet().set("goal", goal_cube).set("relative_to_cube", true));
  };
  auto task = skill::sequence(
      "turn_one_face",
      {build("localize", Arm::A1),
       skill::parallel_phases(
           "two_arms", {{reach(Arm::A1), reach(Arm::A2)},
                        {build("grasp", Arm::A1),
                         build("grasp", Arm::A2, skill::ParameterSet().set("compliant", true))},
                        {nullptr, build("turn", Arm::A2)},
                        {nullptr, build("release", Arm::A2)}})});

  std::cout << skill::describe(*task) << '\n';
  skill::MemoryTrace trace;
  skill::ExecutorOptions options;
  options.trace = &trace;
  io.initialize();
  skill::Executor executor(task, &io, options);
  const skill::Status status = executor.run(60.0);
  std::cout << skill::summarize(trace.events()) << '\n';
  std::printf("outcome: %s at t = %.3f s; face turned %d quarter(s) (%.1f deg)\n",
              std::string(skill::to_string(status)).c_str(), executor.time_s(),
              plant.quarter_turns(), plant.face_angle_rad() * 180.0 / 3.14159265358979);
  if (executor.failure()) std::cout << "cause: " << executor.failure()->to_string() << '\n';
  return status == skill::Status::Succeeded ? 0 : 1;
}
