// A plan executed physically on the MuJoCo cell by the processes: "R L'" (first grasps, a turn,
// slides to swap the holder and the turner at home, a turn, release) on a scrambled cube ends in
// the expected state (the simulator's ground truth, read only here), every turn confirmed from
// the turner's joint 6, wrist torque and jaw width, on the planner's face-diagonal grasps (the
// jaws' V-grooves take the cube's edges). Plans with transfers are run end to end by
// tests/agents/test_run_cli.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "bimanip/agents/lock_step.hpp"
#include "bimanip/agents/plan_execution.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/task/plan_request.hpp"

namespace bimanip::agents {
namespace {

std::vector<cube::FaceTurn> turns(const std::string& moves) {
  return cube::to_face_turns(cube::parse_moves(moves));
}

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

// The plan of `moves` for the sim's cube, which starts unrotated at home (`cell`'s).
task::PlanResult plan_for(const std::string& moves, const robot::CellModel& cell = model()) {
  task::PlannerConfig planner = task::load_planner_config(task::default_planner_config_path());
  planner.start_orientation = 0;
  const task::PlannerSetup setup(cell, planner);
  cube::TwoPhaseSolver solver;
  task::PlanRequest request;
  request.moves = turns(moves);
  return task::make_plan(setup, solver, request);
}

// The run's cell: the nominal sim config.
sim::SimConfig run_config() { return sim::SimConfig{}; }

TEST(PlanExecution, ShortSequenceTurnsTheSimulatedCube) {
  const task::PlanResult plan = plan_for("R L'");
  ASSERT_TRUE(plan.plan.feasible) << plan.plan.reason;
  sim::SimCell cell(model(), run_config());
  const auto scramble = turns("L2 D B' U F2 R'");
  cell.scramble(scramble);
  skill::library::CellIo io(cell, model());
  io.initialize();
  PlanExecution execution(io, plan.steps);
  LockStep system(io, execution, {10, 120.0});
  system.edp().set_sampler([&](const effector::CellHardware& hw) { execution.sample(hw); });
  const MpResult& r = system.run();
  if (!r.success) {
    const auto& lines = system.log().lines();
    for (std::size_t i = lines.size() > 30 ? lines.size() - 30 : 0; i < lines.size(); ++i)
      std::cerr << lines[i] << '\n';
    if (const char* dump = std::getenv("BIMANIP_DUMP_LOG")) {
      std::ofstream f(dump);
      for (const auto& l : lines) f << l << '\n';
    }
  }
  ASSERT_TRUE(r.success) << (r.failure ? r.failure->to_string() : "");

  cube::CubieCube expected;
  for (auto t : scramble) cube::apply(expected, t);
  for (auto t : turns("R L'")) cube::apply(expected, t);
  const sim::CubeTruth truth = cell.cube_truth();
  EXPECT_EQ(truth.state, expected);
  EXPECT_EQ(truth.completed_quarter_turns, 2);
  EXPECT_LT((truth.T_world_cube.translation() - model().T_world_cube_home.translation()).norm(),
            0.005)
      << "the cube should be back on its post";
  ASSERT_EQ(execution.turns().size(), 2u);
  for (const TurnRecord& t : execution.turns()) {
    EXPECT_TRUE(t.confirmed) << t.move;
    EXPECT_NEAR(t.measured_rad, t.planned_rad, 0.05) << t.move;
  }
}

// The cube 3.5 mm off-centre on its 16 mm post along the R layer's axis puts that layer's bottom
// over the post (the middle slice is 19 mm wide): turned where it stands, the layer levers the
// cube up against the holder (campaign seed 74: 10 mm up, 37 N between the hands). Lifted off the
// post by both hands, turned and set down, the chain stays unloaded and the cube is back on it.
struct OffCentreTurn {
  double peak_internal_force_n = 0.0;
  double highest_cube_z_m = 0.0;
  int lift_phases = 0;
  bool turned = false;
  double cube_z_m = 0.0;
};
OffCentreTurn turn_off_centre(double post_lift_m) {
  // The controller knows where the cube stands (as a run's sightings tell it): its cell model's
  // home is the cube's pose; the sim's post stays under the nominal home.
  robot::CellModel known = model();
  known.T_world_cube_home = Eigen::Translation3d(-0.0035, 0, 0) * model().T_world_cube_home;
  const task::PlanResult plan = plan_for("R", known);
  EXPECT_TRUE(plan.plan.feasible) << plan.plan.reason;
  sim::SimCell cell(model(), run_config());
  cell.set_cube_position(known.T_world_cube_home.translation());
  skill::library::CellIo io(cell, known);
  io.initialize();
  PlanExecutionOptions options;
  options.post_lift_m = post_lift_m;
  PlanExecution execution(io, plan.steps, options);
  LockStep system(io, execution, {10, 120.0});
  OffCentreTurn out;
  system.edp().set_sampler([&](const effector::CellHardware& hw) {
    execution.sample(hw);
    if (!execution.turns().empty() && out.cube_z_m == 0.0)
      out.highest_cube_z_m =
          std::max(out.highest_cube_z_m, cell.cube_truth().T_world_cube.translation().z());
  });
  const MpResult& r = system.run();
  EXPECT_TRUE(r.success) << (r.failure ? r.failure->to_string() : "");
  for (const TurnRecord& t : execution.turns())
    out.peak_internal_force_n = std::max(out.peak_internal_force_n, t.peak_internal_force_n);
  for (const auto& l : system.log().lines())
    if (l.find("lift off the post") != std::string::npos) ++out.lift_phases;
  cube::CubieCube expected;
  cube::apply(expected, turns("R")[0]);
  const sim::CubeTruth truth = cell.cube_truth();
  out.turned = truth.state == expected;
  out.cube_z_m = truth.T_world_cube.translation().z();
  return out;
}

TEST(PlanExecution, AnEndLayerOverThePostIsTurnedWithTheCubeLiftedOffIt) {
  const double home_z = model().T_world_cube_home.translation().z();
  const OffCentreTurn lifted = turn_off_centre(PlanExecutionOptions{}.post_lift_m);
  EXPECT_TRUE(lifted.turned);
  EXPECT_GE(lifted.lift_phases, 1);
  EXPECT_LT(lifted.peak_internal_force_n, 10.0);
  EXPECT_NEAR(lifted.cube_z_m, home_z, 0.002) << "the cube should be set down on its post";
  const OffCentreTurn standing = turn_off_centre(0.0);
  EXPECT_EQ(standing.lift_phases, 0);
  EXPECT_GT(standing.highest_cube_z_m - home_z, 0.005) << "the layer no longer levers the cube up";
  EXPECT_GT(standing.peak_internal_force_n, 15.0);
}

// A jammed layer (the sim's jam fault, far beyond the turn's torque limit): the Turn sees the jam
// in the torque, wiggles and re-seats its grip a bounded number of times without forcing it, then
// ends the run naming the jam; the jaws never slid, and the sim's ground truth confirms no layer
// turned.
TEST(PlanExecution, AJamThatWillNotFreeEndsTheRunNamedWithinTheTorqueLimit) {
  const task::PlanResult plan = plan_for("R");
  ASSERT_TRUE(plan.plan.feasible) << plan.plan.reason;
  sim::SimConfig config = run_config();
  config.cube.jam_probability = 1.0;  // every turn start jams
  config.cube.jam_breakaway_factor = 1000.0;
  sim::SimCell cell(model(), config);
  skill::library::CellIo io(cell, model());
  io.initialize();
  PlanExecution execution(io, plan.steps);
  LockStep system(io, execution, {10, 60.0});
  system.edp().set_sampler([&](const effector::CellHardware& hw) { execution.sample(hw); });
  const MpResult& r = system.run();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->guard, "jam_persists") << r.failure->to_string();
  EXPECT_EQ(r.failure->stage, "turn 1/1 R");
  ASSERT_EQ(execution.turns().size(), 1u);
  const TurnRecord& t = execution.turns()[0];
  EXPECT_FALSE(t.confirmed);
  EXPECT_LT(std::abs(t.width_change_m), 0.003) << "the jaws slid over the layer";
  EXPECT_EQ(cell.cube_truth().completed_quarter_turns, 0);
}

}  // namespace
}  // namespace bimanip::agents
