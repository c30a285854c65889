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
                                         "20.0 mm / 8.59 deg"),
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

// A reading the first views leave open sends both arms to their views from below (through their
// via-points), reads again with those images and brings the arms back, then plans with what was
// read; a reading still open there ends identify by name.
struct ReadingRig {
  plant::PlantCell plant{model(), plant::PlantConfig{}};
  skill::library::CellIo io{plant, model()};
  cube::TwoPhaseSolver solver;
  std::vector<CubeReading> readings;  // what read_cube returns, in turn
  std::vector<std::string> stages_read;
  CubeTask task;
  explicit ReadingRig(std::vector<CubeReading> r)
      : readings(std::move(r)),
        task(io, task::load_planner_config(task::default_planner_config_path()), solver, config()) {
  }

  CubeTaskConfig config() {
    CubeTaskConfig c = Rig::config();
    const effector::JointVector q = effector::JointVector::Constant(0.1);
    c.other_views = {{"arm2_eye", Arm::A2, q, {}}};
    c.more_views = [q] { return std::vector<ViewPoint>{{"arm2_eye", Arm::A2, q * 2, {q * 3}}}; };
    c.read_cube = [this](const std::string& stage) {
      stages_read.push_back(stage);
      CubeReading r = readings.front();
      readings.erase(readings.begin());
      return r;
    };
    return c;
  }
};

CubeReading open_reading() {
  CubeReading r;
  r.check = "unambiguous";
  r.detail = "two readings explain the colours equally well";
  return r;
}

CubeReading read_as(const std::string& moves) {
  cube::CubieCube s;
  for (const cube::FaceTurn t : cube::inverse(cube::to_face_turns(cube::parse_moves(moves))))
    cube::apply(s, t);
  CubeReading r;
  r.ok = true;
  r.facelets = cube::to_facelets(s);
  r.seen = std::string(54, '?');
  return r;
}

TEST(CubeTask, AReadingLeftOpenLooksAgainFromBelowThenPlans) {
  ReadingRig rig({open_reading(), read_as("R L'")});
  const auto to_views = rig.task.next(nullptr);
  ASSERT_TRUE(to_views.has_value());
  EXPECT_EQ(to_views->skills.size(), 1U);  // arm2 to its viewing pose (the global camera stays)
  PhaseOutcome o{*to_views, {}, {}, 0.0, 2.0};
  const auto look = rig.task.next(&o);
  ASSERT_TRUE(look.has_value());
  ASSERT_EQ(look->senses.size(), 2U);  // the localizing camera and arm2's
  o = seen(*look, cube_at(0, 0, 0));
  const auto below = rig.task.next(&o);
  ASSERT_TRUE(below.has_value());
  EXPECT_EQ(below->name, "to the views from below");
  ASSERT_EQ(below->skills.size(), 1U);
  const skill::ConfigPath& down = below->skills[0].command.parameters.path("path");
  ASSERT_EQ(down.size(), 2U);  // the via-point, then the view
  EXPECT_DOUBLE_EQ(down[0][0], 0.3);
  EXPECT_DOUBLE_EQ(down[1][0], 0.2);
  o = PhaseOutcome{*below, {}, {}, 3.1, 6.0};
  const auto looks = rig.task.next(&o);
  ASSERT_TRUE(looks.has_value());
  EXPECT_EQ(looks->senses.size(), 1U);
  o = PhaseOutcome{*looks, {}, {}, 6.0, 6.1};
  const auto back = rig.task.next(&o);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->name, "back to the viewing poses");
  // The way back goes through the same via-point to the first viewing pose.
  ASSERT_EQ(back->skills.size(), 1U);
  EXPECT_EQ(back->skills[0].arm, Arm::A2);
  const skill::ConfigPath& up = back->skills[0].command.parameters.path("path");
  ASSERT_EQ(up.size(), 2U);
  EXPECT_DOUBLE_EQ(up[0][0], 0.3);
  EXPECT_DOUBLE_EQ(up[1][0], 0.1);
  o = PhaseOutcome{*back, {}, {}, 6.1, 9.0};
  const auto first = rig.task.next(&o);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(rig.stages_read, (std::vector<std::string>{"identify", "identify"}));
  EXPECT_EQ(rig.task.report().identified, read_as("R L'").facelets);
  EXPECT_FALSE(rig.task.report().plan.is_null());
}

TEST(CubeTask, AReadingStillOpenFromBelowEndsIdentifyByName) {
  ReadingRig rig({open_reading(), open_reading()});
  std::optional<Phase> phase = rig.task.next(nullptr);
  PhaseOutcome o{*phase, {}, {}, 0.0, 2.0};
  phase = rig.task.next(&o);
  o = seen(*phase, cube_at(0, 0, 0));
  for (int i = 0; i < 3; ++i) {  // below, the looks, back
    phase = rig.task.next(&o);
    ASSERT_TRUE(phase.has_value());
    o = PhaseOutcome{*phase, {}, {}, 3.0 + i, 4.0 + i};
  }
  try {
    (void)rig.task.next(&o);
    FAIL() << "planned on an open reading";
  } catch (const TaskFailure& e) {
    EXPECT_EQ(e.stage(), "identify");
    EXPECT_EQ(e.check(), "unambiguous");
  }
}

}  // namespace
}  // namespace bimanip::agents
