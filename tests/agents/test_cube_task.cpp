// The run's task plans from where the camera saw the cube: the localize phase's outcome is made
// here (what the camera "saw"), and the task's plan is read before any phase runs on a cell.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "bimanip/agents/cube_task.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/planner_setup.hpp"

namespace bimanip::agents {
namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

struct Rig {
  plant::PlantCell plant{model(), plant::PlantConfig{}};
  skill::library::CellIo io{plant, model()};
  cube::TwoPhaseSolver solver;
  CubeTask task;
  Rig()
      : task(io, task::load_planner_config(task::default_planner_config_path()), solver, config()) {
  }

  static CubeTaskConfig config() {
    CubeTaskConfig c;  // the global camera: no viewing motion, the localize phase comes first
    c.given_moves = cube::to_face_turns(cube::parse_moves("R L'"));
    c.identify = [moves = c.given_moves] {
      cube::CubieCube s;
      for (const cube::FaceTurn t : cube::inverse(moves)) cube::apply(s, t);
      return s;
    };
    c.identify_source = "the test";
    return c;
  }
};

// The cube at the handling pose moved by (dx, dy) in the world and turned by yaw about z.
Eigen::Isometry3d cube_at(double dx, double dy, double yaw_deg) {
  Eigen::Isometry3d T = model().T_world_cube_home;
  T.translation() += Eigen::Vector3d(dx, dy, 0.0);
  T.linear() =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      T.linear();
  return T;
}

PhaseOutcome seen(const Phase& look, const Eigen::Isometry3d& T_world_cube) {
  PhaseOutcome o{look, {}, {}, 3.0, 3.1};
  SenseReport r;
  r.camera = "global";
  r.job = "localize";
  r.result.ok = true;
  r.result.T_world_cube = T_world_cube;
  r.result.facelets.assign(54, '?');
  r.result.detail = "made by the test";
  o.senses.push_back(r);
  return o;
}

// How far the first Grasp step's jaw centre is from the face axes of the cube at T: the jaws
// close on the face's diagonal, so the centre lies on the axis through the cube's centre.
double off_face_axis_m(const nlohmann::json& plan, const Eigen::Isometry3d& T) {
  for (const auto& step : plan["steps"]) {
    if (step["skill"] != "Grasp") continue;
    const auto& p = step["T_world_tool"]["position"];
    const Eigen::Vector3d d =
        T.inverse() * Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    const Eigen::Vector3d a = d.cwiseAbs();
    return a.sum() - a.maxCoeff();  // the two components across the axis the grasp is on
  }
  return 1e9;
}

TEST(CubeTask, PlansTheFirstGraspsOnTheLocalizedPose) {
  Rig rig;
  const auto look = rig.task.next(nullptr);
  ASSERT_TRUE(look.has_value());
  ASSERT_EQ(look->stage, "localize");
  ASSERT_EQ(look->senses.size(), 1U);
  const Eigen::Isometry3d T = cube_at(0.0035, -0.0035, -3.0);
  const PhaseOutcome o = seen(*look, T);
  const auto first = rig.task.next(&o);
  ASSERT_TRUE(first.has_value());
  const CubeTaskReport& r = rig.task.report();
  EXPECT_EQ(r.orientation, 0);
  EXPECT_NEAR(r.localize_error_m, 0.0035 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.localize_error_rad, 3 * M_PI / 180, 1e-9);
  ASSERT_FALSE(r.plan.is_null());
  EXPECT_EQ(r.plan["steps"][0]["purpose"], "first grasp");
  EXPECT_LT(off_face_axis_m(r.plan, T), 1e-9) << r.plan["steps"][1].dump();
  // Not where the handling pose would have put it: 3 mm across the same axis there.
  EXPECT_GT(off_face_axis_m(r.plan, model().T_world_cube_home), 0.002);
}

TEST(CubeTask, RefusesACubeBeyondTheHomeToleranceNamingTheBound) {
  Rig rig;
  const auto look = rig.task.next(nullptr);
  ASSERT_TRUE(look.has_value());
  const PhaseOutcome o = seen(*look, cube_at(0.024, 0.0, 0.0));
  try {
    (void)rig.task.next(&o);
    FAIL() << "a cube 24 mm off was taken";
  } catch (const TaskFailure& e) {
    EXPECT_EQ(e.stage(), "localize");
    EXPECT_EQ(e.check(), "at_handling_pose");
    EXPECT_NE(std::string(e.what()).find("24.0 mm / 0.00 deg from the handling pose, beyond the "
                                         "20.0 mm / 5.73 deg"),
              std::string::npos)
        << e.what();
  }
}

// The plan's steps all reported done, yet the final look sees no face where the cube was put
// down: the run fails naming the look, not "solved".
TEST(CubeTask, AFinalLookThatSeesNoCubeFailsTheRun) {
  Rig rig;
  auto phase = rig.task.next(nullptr);
  PhaseOutcome o = seen(*phase, cube_at(0, 0, 0));
  double t = 3.1;
  for (int i = 0; i < 1000 && (phase = rig.task.next(&o)); ++i) {
    o = PhaseOutcome{*phase, {}, {}, t, t + 0.1};
    t += 0.1;
    if (phase->stage != "look") continue;
    o = seen(*phase, cube_at(0, 0, 0));
    o.senses.front().job = "look";
    o.senses.front().result.detail = "0 stickers sampled";  // facelets all '?'
    try {
      (void)rig.task.next(&o);
      FAIL() << "a look without the cube ended the task";
    } catch (const TaskFailure& e) {
      EXPECT_EQ(e.stage(), "look");
      EXPECT_EQ(e.check(), "cube_seen");
    }
    return;
  }
  FAIL() << "the task never reached its final look";
}

}  // namespace
}  // namespace bimanip::agents
