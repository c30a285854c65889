// The planner on the real cell (config/cell.yaml, config/task.yaml, robot/'s kinematics).

#include <gtest/gtest.h>

#include <random>

#include "bimanip/cube/move.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/task/cube_orientation.hpp"
#include "bimanip/task/fixed_rule_planner.hpp"
#include "bimanip/task/manipulation_planner.hpp"
#include "bimanip/task/plan_benchmark.hpp"
#include "bimanip/task/plan_output.hpp"
#include "bimanip/task/plan_verifier.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "bimanip/task/turn_graph.hpp"
#include "bimanip/task/turn_option.hpp"
#include "planner_fixture.hpp"

namespace bimanip::task {
namespace {

const PlannerSetup& setup() {
  static const auto s = PlannerSetup::load();
  return *s;
}

// The cube the turns solve: the solved cube scrambled by their inverse.
cube::CubieCube scrambled_for(const std::vector<cube::FaceTurn>& turns) {
  cube::CubieCube c;
  for (const auto& t : cube::inverse(turns)) cube::apply(c, t);
  return c;
}

Verification replay(const ManipulationPlan& plan) {
  const auto steps = to_skills(setup().cell(), plan);
  return verify_plan(setup().oracle(), setup().cell().layout().geometry,
                     plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
}

TEST(RealCell, EveryGraspOfOptimalAndFixedPlansPassesTheIndependentReplay) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto moves = test::random_turns(8, seed);
    for (const ManipulationPlan& plan :
         {plan_optimal(setup().cell(), moves), plan_fixed(setup().cell(), moves)}) {
      ASSERT_TRUE(plan.feasible) << plan.strategy << ": " << plan.reason;
      const Verification v = replay(plan);
      EXPECT_TRUE(v.ok) << plan.strategy << " seed " << seed << ": " << v.error;
      EXPECT_GE(v.grasps_checked, 2 + 2 * static_cast<int>(moves.size() - 1) / 2);
      EXPECT_EQ(v.turns_made, moves);
      EXPECT_TRUE(v.final_cube.is_solved());
    }
  }
}

TEST(RealCell, ReplayCatchesAGraspThatIsNotWhereItClaims) {
  const auto plan = plan_optimal(setup().cell(), test::random_turns(3, 4));
  ASSERT_TRUE(plan.feasible);
  auto steps = to_skills(setup().cell(), plan);
  for (auto& s : steps)
    if (s.skill == SkillKind::Grasp) {
      s.grasp.roll = (s.grasp.roll + 1) % 4;  // claims another roll than the joints reach
      break;
    }
  const Verification v =
      verify_plan(setup().oracle(), setup().cell().layout().geometry,
                  plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("grasp"), std::string::npos) << v.error;
}

TEST(RealCell, WristStaysInsideItsRangeEvenForRepeatedTurnsOneWay) {
  // R R R R ... would wind joint 6 past its range if one arm always turned the same way.
  std::vector<cube::FaceTurn> moves;
  moves.reserve(6);
  for (int i = 0; i < 6; ++i) moves.push_back({i % 2 ? cube::Face::L : cube::Face::R, 1});
  const ManipulationPlan plan = plan_optimal(setup().cell(), moves);
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const auto& kin = setup().kinematics();
  for (const auto& s : to_skills(setup().cell(), plan)) {
    EXPECT_TRUE(kin.arm(index(s.arm)).within_limits(s.q_target));
    EXPECT_LE(std::abs(s.q_target[5]), 167.9 * M_PI / 180.0);
  }
  EXPECT_TRUE(replay(plan).ok) << replay(plan).error;
}

TEST(RealCell, HalfTurnsSplitOverBothWristsReplayAsOneTurn) {
  // Half turns are cheapest split: both wrists a quarter at once. The plan shows it as two Turn
  // steps, the second `with_previous`; the replay counts them as one face turn.
  const std::vector<cube::FaceTurn> moves{
      {cube::Face::R, 2}, {cube::Face::U, 2}, {cube::Face::F, 1}};
  const ManipulationPlan plan = plan_optimal(setup().cell(), moves);
  ASSERT_TRUE(plan.feasible) << plan.reason;
  auto steps = to_skills(setup().cell(), plan);
  int split = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (!steps[i].with_previous) continue;
    ++split;
    ASSERT_EQ(steps[i - 1].skill, SkillKind::Turn);
    EXPECT_NE(steps[i - 1].arm, steps[i].arm);
    EXPECT_EQ(steps[i - 1].move, steps[i].move);
    EXPECT_NEAR(std::abs(steps[i].angle_rad), M_PI / 2, 1e-12);
    EXPECT_EQ(steps[i].start_s, steps[i - 1].start_s);  // both wrists at once
    EXPECT_NEAR(steps[i].duration_s, steps[i - 1].duration_s, 0.3);
  }
  EXPECT_EQ(split, 2);
  const Verification v = replay(plan);
  EXPECT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.turns_made, moves);
  // A second wrist that does not follow the other arm's turn is caught.
  for (auto& s : steps)
    if (s.with_previous) {
      s.with_previous = false;
      break;
    }
  const Verification broken =
      verify_plan(setup().oracle(), setup().cell().layout().geometry,
                  plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
  EXPECT_NE(broken.turns_made, moves);  // R R instead of R2: not the plan's turns
  for (std::size_t i = 1; i < steps.size(); ++i)
    if (steps[i].skill == SkillKind::Turn && steps[i - 1].skill != SkillKind::Turn) {
      steps[i].with_previous = true;
      break;
    }
  const Verification orphan =
      verify_plan(setup().oracle(), setup().cell().layout().geometry,
                  plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
  EXPECT_FALSE(orphan.ok);
  EXPECT_NE(orphan.error.find("with_previous"), std::string::npos) << orphan.error;
}

TEST(RealCell, BenchmarkFloorsAreBelowTheOptimalPlansAndTheSplitAddsUp) {
  PlanBenchOptions options;
  options.states = 3;
  options.alternatives = 2;
  const auto figures = run_plan_benchmark(setup(), options);
  EXPECT_EQ(figures["feasible_pct"], 100.0);
  EXPECT_GE(figures["time_vs_floor"]["min"].get<double>(), 1.0);
  EXPECT_GE(figures["time_vs_transition_floor"]["min"].get<double>(), 1.0 - 1e-12);
  EXPECT_GT(figures["transition_floor_ratio_vs_fixed"]["mean"].get<double>(),
            figures["floor_ratio_vs_fixed"]["mean"].get<double>());  // the motions count
  const auto& split = figures["time_split_s"]["optimal"];
  const double total = split["gripper_s"].get<double>() + split["arm_motion_s"].get<double>() +
                       split["turn_motion_s"].get<double>() +
                       split["turn_overhead_s"].get<double>();
  EXPECT_NEAR(total, figures["estimated_time_s"]["mean"].get<double>(), 1e-6);
  // One thread plans: its CPU time is positive and cannot exceed the wall time, but for the two
  // clocks' accounting (here the thread clock ran up to 3 us ahead over a 40 ms plan).
  const auto& cpu = figures["planning_cpu_time_ms"];
  EXPECT_GT(cpu["min"].get<double>(), 0.0);
  EXPECT_LE(cpu["max"].get<double>(), 1.01 * figures["planning_time_ms"]["max"].get<double>());
}

TEST(RealCell, FixedRuleIsFeasibleAndNeverCheaperThanTheOptimum) {
  for (std::uint32_t seed = 10; seed < 15; ++seed) {
    const auto moves = test::random_turns(10, seed);
    const auto optimal = plan_optimal(setup().cell(), moves);
    const auto fixed = plan_fixed(setup().cell(), moves);
    ASSERT_TRUE(optimal.feasible && fixed.feasible) << optimal.reason << fixed.reason;
    EXPECT_LE(optimal.estimated_time_s, fixed.estimated_time_s + 1e-9) << "seed " << seed;
    EXPECT_EQ(fixed.regrasps(setup().cell()).slide, 0);                // the rule never slides
    for (const auto& t : fixed.turns) EXPECT_FALSE(t.option.split());  // one wrist turns
  }
}

TEST(RealCell, JsonHasTheSchemaMembers) {
  const auto plan = plan_optimal(setup().cell(), test::random_turns(4, 2));
  const auto j = plan_to_json(setup().cell(), plan, to_skills(setup().cell(), plan));
  for (const char* key :
       {"moves", "estimated_time_s", "gripper_closures", "regrasps", "feasible", "steps"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* kind : {"full", "slide", "transfer", "handover"})
    EXPECT_TRUE(j["regrasps"].contains(kind));
  EXPECT_EQ(j["moves"], cube::format_moves(plan.moves));
  ASSERT_FALSE(j["steps"].empty());
  for (const auto& s : j["steps"]) {
    EXPECT_TRUE(s.contains("skill") && s.contains("arm") && s.contains("q_target"));
    if (s["skill"] == "Grasp") {
      EXPECT_TRUE(s["grasp"].contains("type") && s["grasp"].contains("approach_world"));
    }
    if (s["skill"] == "Turn") {
      EXPECT_TRUE(s["turn"].contains("axis_world") && s["turn"].contains("angle_rad"));
    }
  }
}

TEST(RealCell, BadPlannerConfigNamesTheKey) {
  const auto message = [](const std::string& yaml) {
    try {
      (void)parse_planner_config(yaml, "test.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("planner: {times: {slide_s: -1}}").find("planner.times.slide_s"),
            std::string::npos);
  EXPECT_NE(message("planner: {times: {gripper_speed: 1}}").find("gripper_speed: unknown key"),
            std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0]]}").find("cube_positions[0]"),
            std::string::npos);
  EXPECT_NE(message("planner: {start_orientation: 30}").find("start_orientation"),
            std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0, 0], {offset: [0, 0, 0.1], spin: 1}]}")
                .find("cube_positions[1].spin: unknown key"),
            std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0, 0], {rpy_deg: [0, 45]}]}")
                .find("cube_positions[1].rpy_deg"),
            std::string::npos);
  EXPECT_NE(
      message("planner: {cube_positions: [{offset: [0, 0, 0], rpy_deg: [0, 0, 90]}]}").find("home"),
      std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0, 0], {turns: maybe}]}")
                .find("cube_positions[1].turns"),
            std::string::npos);
  EXPECT_NE(message("planner: {cube_positions: [[0, 0, 0], {supported: 2}]}")
                .find("cube_positions[1].supported"),
            std::string::npos);
  EXPECT_NE(message("planner: {pre_grasp_offset: -0.01}").find("planner.pre_grasp_offset"),
            std::string::npos);
  EXPECT_NE(message("planner: {pre_grasp_offset: far}").find("planner.pre_grasp_offset"),
            std::string::npos);
  const PlannerConfig ok = parse_planner_config(
      "planner: {cube_positions: [[0, 0, 0], [0.1, 0, 0], {offset: [0, 0, 0.1], rpy_deg: [90, 0, "
      "0], turns: true, supported: true}], pre_grasp_offset: 0.04}",
      "test.yaml");
  ASSERT_EQ(ok.cube_sites.size(), 3U);
  EXPECT_TRUE(ok.cube_sites[0].turns);
  EXPECT_FALSE(ok.cube_sites[1].turns);  // a plain position is a hand-over station
  EXPECT_TRUE(ok.cube_sites[2].turns);
  EXPECT_TRUE(ok.cube_sites[0].supported);  // home stands on its post unless it says otherwise
  EXPECT_FALSE(ok.cube_sites[1].supported);
  EXPECT_TRUE(ok.cube_sites[2].supported);
  EXPECT_DOUBLE_EQ(ok.pre_grasp_offset_m, 0.04);
  EXPECT_NEAR((ok.cube_sites[2].rotation * Eigen::Vector3d::UnitY()).z(), 1.0, 1e-12);
}

TEST(RealCell, OnThePostOnlyTheF1ArmTurnsElsewhereTheF2SideMayTurnTheCube) {
  // A whole-cube turn (the f2 side's, or a split one) on the post would drag the cube over it.
  const PlanningCell& cell = setup().cell();
  std::vector<TurnOption> options;
  std::array<int, 2> f2_turns{};  // home, diagonal site
  int home_options = 0;
  for (int f = 0; f < cube::kFaces; ++f)
    for (const auto& c : cell.turn_ready(static_cast<cube::Face>(f)))
      for (std::uint8_t q = 1; q <= 3; ++q) {
        enumerate_turns(cell, c, {static_cast<cube::Face>(f), q}, options);
        const bool home = Placement::from_index(c.placement).position == 0;
        for (const auto& o : options) {
          home_options += home ? 1 : 0;
          if (o.turner != f1_arm(cell, c) || o.split()) ++f2_turns[home ? 0 : 1];
        }
      }
  EXPECT_GT(home_options, 0);
  EXPECT_EQ(f2_turns[0], 0);
  EXPECT_GT(f2_turns[1], 0);
}

TEST(RealCell, EveryGraspItUsesHasItsPreGraspPoseOnTheSameJointSolution) {
  // The run approaches from and retracts to the pose 6 cm back along the approach; the planner
  // keeps only grasps where that pose is within the joint limits next to the grasp's joints.
  const PlanningCell& cell = setup().cell();
  const double d = cell.layout().pre_grasp_offset_m;
  ASSERT_DOUBLE_EQ(d, 0.06);
  for (int id = 0; id < cell.state_count(); id += 7) {
    const ArmState& s = cell.state(id);
    const Eigen::Isometry3d T = cell.T_world_tool(s.placement, s.grasp);
    const auto pre = setup().oracle().nearest(s.arm, T * Eigen::Translation3d(0, 0, -d), s.q);
    ASSERT_TRUE(pre.has_value()) << "state " << id;
    EXPECT_LE((*pre - s.q).cwiseAbs().maxCoeff(), 0.5) << "state " << id;
  }
  // The check matters: without it the cell has grasps whose pre-grasp pose is out of reach.
  PlannerConfig unchecked = load_planner_config(default_planner_config_path());
  unchecked.pre_grasp_offset_m = 0.0;
  const PlannerSetup all(robot::load_cell_model(robot::default_cell_path()), unchecked);
  EXPECT_GT(all.cell().state_count(), cell.state_count());
}

TEST(RealCell, AMeasuredStartPoseSnapsToItsOrientationKeepingPositionAndYaw) {
  // Orientation 7, turned -3 degrees about the world z, with roll/pitch noise of the measurement.
  const Eigen::Matrix3d noise =
      Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
  measured.linear() =
      Eigen::AngleAxisd(-3 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() * noise *
      orientation_matrix(7);
  measured.translation() = Eigen::Vector3d(0.0035, -0.0035, 1.2003);
  const SnappedStart s = snap_start_pose(measured);
  EXPECT_EQ(s.orientation, 7);
  EXPECT_NEAR(s.yaw_rad, -3 * M_PI / 180, 1e-4);
  EXPECT_NEAR(s.residual_rad, 3 * M_PI / 180, 2e-3);
  EXPECT_TRUE(s.position.isApprox(measured.translation(), 1e-12));
  // The planner's pose keeps the position and yaw and drops the roll/pitch noise.
  const Eigen::Isometry3d T = s.T_world_cube();
  EXPECT_TRUE(T.translation().isApprox(measured.translation(), 1e-12));
  EXPECT_LT(Eigen::AngleAxisd(T.linear().transpose() * measured.linear()).angle(), 0.0041);
  EXPECT_TRUE((T.linear() * orientation_matrix(7).transpose() * Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(RealCell, FirstGraspsArePlannedOnTheMeasuredStartPose) {
  // The run localizes the cube 5 mm / 3 degrees off its handling pose: the first grasps' tool
  // poses and joint goals must hold it there, not at the model's home.
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  PlannerConfig config = load_planner_config(default_planner_config_path());
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
  measured.linear() =
      Eigen::AngleAxisd(-3 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  measured.translation() =
      model.T_world_cube_home.translation() + Eigen::Vector3d(0.0035, -0.0035, -0.0002);
  config.start_T_world_cube = measured;
  const PlannerSetup shifted(model, config);
  EXPECT_EQ(shifted.cell().start_placement(), 0);
  EXPECT_TRUE(shifted.start_T_world_cube().isApprox(measured, 1e-12));

  const std::vector<cube::FaceTurn> moves = cube::to_face_turns(cube::parse_moves("R L'"));
  const ManipulationPlan plan = plan_optimal(shifted.cell(), moves);
  ASSERT_TRUE(plan.feasible) << plan.reason;
  const auto steps = to_skills(shifted.cell(), plan);
  int first_grasps = 0;
  for (const SkillStep& s : steps) {
    if (s.purpose != StepPurpose::FirstGrasp || s.skill != SkillKind::Grasp) continue;
    ++first_grasps;
    const Eigen::Isometry3d expected =
        measured * T_cube_tool(s.grasp, shifted.cell().layout().geometry);
    EXPECT_LT((s.T_world_tool.translation() - expected.translation()).norm(), 1e-9)
        << grasp_name(s.grasp);
    EXPECT_LT(Eigen::AngleAxisd(s.T_world_tool.linear().transpose() * expected.linear()).angle(),
              1e-9)
        << grasp_name(s.grasp);
    const Eigen::Isometry3d reached = shifted.oracle().forward(s.arm, s.q_target);
    EXPECT_LT((reached.translation() - expected.translation()).norm(), 1e-6) << grasp_name(s.grasp);
    // The same grasp at the model's home is 5 mm away: the shift is not lost on the way.
    const Eigen::Isometry3d nominal =
        setup().cell().T_world_tool(setup().cell().start_placement(), s.grasp);
    EXPECT_GT((nominal.translation() - expected.translation()).norm(), 0.004);
  }
  EXPECT_EQ(first_grasps, 2);  // R and L are turned at home: both arms take the cube there
  // The whole plan replays from the measured pose (the cube tracked through every step).
  const Verification v = verify_plan(shifted.oracle(), shifted.cell().layout().geometry, measured,
                                     scrambled_for(moves), steps);
  EXPECT_TRUE(v.ok) << v.error;
  EXPECT_TRUE(v.final_cube.is_solved());
}

TEST(RealCell, CellTheJawsCannotHoldIsRejected) {
  auto model = robot::load_cell_model(robot::default_cell_path());
  model.cube_size_m = 0.09;  // its diagonal is wider than the jaws open
  try {
    PlannerSetup s(model, PlannerConfig{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("infeasible cell"), std::string::npos) << e.what();
  }
}

TEST(RealCell, ArmsTooFarApartGiveAnInfeasiblePlanWithTheReason) {
  auto model = robot::load_cell_model(robot::default_cell_path());
  model.T_world_base[0].translation().x() = -3.0;
  PlannerSetup far(model, PlannerConfig{});
  const auto plan = plan_optimal(far.cell(), test::random_turns(2, 1));
  EXPECT_FALSE(plan.feasible);
  EXPECT_NE(plan.reason.find("arm1"), std::string::npos) << plan.reason;
}

TEST(RealCell, HomeTurnsOnlyTheAxisBetweenTheArmsTheDiagonalSiteTurnsOthers) {
  // Why the diagonal site exists: at home (axis-aligned) each orientation lets the arms turn only
  // the two faces facing them; at the site with a body diagonal along the line between the arms
  // each face turns in other orientations too (by the arm on whose side it faces), and over the
  // orientations each arm holds each face's layer. With the executor's 6 cm pre-grasp pose
  // checked, the site turns each face in 8 orientations, none of them home's.
  const PlanningCell& cell = setup().cell();
  ASSERT_EQ(cell.layout().cube_sites.size(), 2U);
  for (int f = 0; f < cube::kFaces; ++f) {
    PerArm<bool> f1_arms{};
    int diagonal_only = 0;
    for (int o = 0; o < kOrientations; ++o) {
      bool home = false;
      bool diagonal = false;
      for (const auto& c : cell.turn_ready(static_cast<cube::Face>(f))) {
        const Placement p = Placement::from_index(c.placement);
        if (p.orientation != o) continue;
        (p.position == 0 ? home : diagonal) = true;
        if (p.position == 1) f1_arms[f1_arm(cell, c)] = true;
      }
      diagonal_only += diagonal && !home ? 1 : 0;
      // At home the face must lie on the world x axis (8 of the 24 orientations).
      const double along_x =
          std::abs((orientation_matrix(o) * face_normal(static_cast<cube::Face>(f))).x());
      EXPECT_EQ(home, along_x > 0.5) << "face " << f << " orientation " << o;
    }
    EXPECT_GE(diagonal_only, 8) << "face " << f;
    EXPECT_TRUE(f1_arms[Arm::A1] && f1_arms[Arm::A2]) << "face " << f;
  }
}

TEST(RealCell, PrecomputedTransitionCostsAreTheCheapestEnumeratedTransition) {
  const PlanningCell& cell = setup().cell();
  std::mt19937 rng(3);
  std::vector<Transition> all;
  int finite = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto from = static_cast<cube::Face>(rng() % 6);
    const auto to = static_cast<cube::Face>(rng() % 6);
    const auto& a = cell.graph().nodes(from);
    const auto& b = cell.graph().nodes(to);
    const std::size_t i = rng() % a.size();
    const std::size_t j = rng() % b.size();
    const double table = cell.graph().transitions(from, to)[i * b.size() + j];
    enumerate_transitions(cell, a[i], b[j], all);
    double best = kNoPath;
    for (const auto& t : all) best = std::min(best, t.cost_s);
    if (best == kNoPath) {
      EXPECT_EQ(table, kNoPath);
      continue;
    }
    ++finite;
    EXPECT_NEAR(table, best, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(finite, 60);  // many random pairs have no transition in the model
}

// The real oracle, except that its arms always touch: a replay that checks clearance must fail.
class CollidingOracle : public GraspOracle {
 public:
  explicit CollidingOracle(const GraspOracle& real) : real_(real) {}
  std::vector<JointVector> solutions(Arm arm, const Eigen::Isometry3d& T,
                                     std::string* why) const override {
    return real_.solutions(arm, T, why);
  }
  [[nodiscard]] std::optional<JointVector> nearest(Arm arm, const Eigen::Isometry3d& T,
                                                   const JointVector& seed) const override {
    return real_.nearest(arm, T, seed);
  }
  [[nodiscard]] Eigen::Isometry3d forward(Arm arm, const JointVector& q) const override {
    return real_.forward(arm, q);
  }
  [[nodiscard]] bool within_limits(Arm arm, const JointVector& q) const override {
    return real_.within_limits(arm, q);
  }
  bool arms_clear(const JointVector&, const JointVector&, std::string*) const override {
    return false;
  }

 private:
  const GraspOracle& real_;
};

TEST(RealCell, ReplayChecksTheArmsClearanceWhileBothHold) {
  const auto plan = plan_optimal(setup().cell(), test::random_turns(2, 5));
  ASSERT_TRUE(plan.feasible);
  const auto steps = to_skills(setup().cell(), plan);
  EXPECT_TRUE(replay(plan).ok) << replay(plan).error;
  const CollidingOracle colliding(setup().oracle());
  const Verification v =
      verify_plan(colliding, setup().cell().layout().geometry,
                  plan_start_pose(setup().cell(), plan), scrambled_for(plan.moves), steps);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("arms collide"), std::string::npos) << v.error;
}

}  // namespace
}  // namespace bimanip::task
