// The skill library on the test plant: each scenario drives one skill down one of its edges.
#include <gtest/gtest.h>

#include <numbers>

#include "bimanip/robot/cell_loader.hpp"
#include "skill_scenarios.hpp"

using namespace bimanip;
using namespace bimanip::skill::library;
using namespace bimanip::skill::library::testing;
using skill::Status;

namespace {
bool fired(const ScenarioResult& r, const std::string& edge) { return r.fired.count(edge) > 0; }
}  // namespace

TEST(Localize, FindsTheCubeInTheGlobalCamera) {
  const auto r = run_scenario("localize_found");
  EXPECT_EQ(r.status, Status::Succeeded) << r.failure;
  EXPECT_LT((r.located.translation() - Eigen::Vector3d(0, 0, 1.2)).norm(), 0.003);
}

TEST(Localize, RetriesThenFinds) {
  const auto r = run_scenario("localize_retry");
  EXPECT_EQ(r.status, Status::Succeeded) << r.failure;
  EXPECT_TRUE(fired(r, "localize:capture->wait"));
  EXPECT_TRUE(fired(r, "localize:wait->capture"));
}

TEST(Localize, NothingFoundIsAFailure) {
  const auto r = run_scenario("localize_nothing");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "nothing_found");
}

TEST(Reach, LocalizeThenReachRelativeToTheCube) {
  const auto r = run_scenario("localize_then_reach");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  const auto& cell = robot::load_cell_model(robot::default_cell_path());
  const Eigen::Isometry3d goal =
      grasp_pose(cell, effector::Arm::A1, cell.T_world_cube_home, 0.0095);
  EXPECT_LT((r.arm1_tool.translation() - goal.translation()).norm(), 0.004);
}

// The goal stays where it is on the cube, wherever the cube is and whatever arm1's base error:
// the eye camera sees the cube in the arm's own frame.
TEST(Reach, ALookMovesTheGoalWithTheSightedCube) {
  const auto& cell = robot::load_cell_model(robot::default_cell_path());
  for (const char* name : {"reach_looks", "reach_looks_with_base_error"}) {
    const auto r = run_scenario(name);
    ASSERT_EQ(r.status, Status::Succeeded) << name << ": " << r.failure << r.summary;
    EXPECT_TRUE(fired(r, "arm1.reach:look->align")) << name;
    EXPECT_FALSE(fired(r, "arm1.reach:transit->approach")) << name << ": the look was skipped";
    Eigen::Isometry3d cube = cell.T_world_cube_home;
    cube.translation() = r.cube_position;
    const Eigen::Isometry3d goal = grasp_pose(cell, effector::Arm::A1, cube, 0.0095);
    EXPECT_LT((r.arm1_tool.translation() - goal.translation()).norm(), 0.0015) << name;
  }
  // Sighted as localized (the plan's pose), the cube's offset is the hand's frame offset.
  const auto r = run_scenario("reach_looks");
  EXPECT_LT((r.arm1_frame_offset - Eigen::Vector3d(0.004, -0.003, 0)).norm(), 0.0015)
      << r.arm1_frame_offset.transpose();
}

TEST(Reach, ALookThatFindsNothingLooksAgainFromTheNextLookPose) {
  const auto r = run_scenario("reach_looks_again");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:look->next_look"));
  EXPECT_TRUE(fired(r, "arm1.reach:next_look->look"));
  EXPECT_TRUE(fired(r, "arm1.reach:look->align"));
}

// The frame offsets: arm1's is 1 mm, arm2's (-3, 3) mm, so a cube arm2 put down 5 mm off the
// plan's pose stands (4, -3) mm off in arm1's frame.
TEST(Reach, AnUnsightedGoalMovesByTheHandsFrameOffsets) {
  const auto& cell = robot::load_cell_model(robot::default_cell_path());
  const auto r = run_scenario("reach_unsighted_by_frame_offsets");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:look->align")) << r.summary;  // not_sighted, at the last pose
  EXPECT_TRUE(fired(r, "arm1.reach:look->next_look"));
  Eigen::Isometry3d cube = cell.T_world_cube_home;
  cube.translation() = r.cube_position;
  const Eigen::Isometry3d goal = grasp_pose(cell, effector::Arm::A1, cube, 0.0095);
  EXPECT_LT((r.arm1_tool.translation() - goal.translation()).norm(), 0.0015);
}

TEST(Reach, ASightingMeasuresTheHandsFrameOffset) {
  const auto r = run_scenario("reach_sights_a_placed_cube");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  // Sighted (4, -3) mm from where arm2 put it: arm1's frame is that far from arm2's, and (its
  // first) arm1's frame offset against the localize camera is that plus arm2's (-3, 3) mm.
  EXPECT_LT((r.arm1_relative_offset - Eigen::Vector3d(0.004, -0.003, 0.0)).norm(), 0.0015)
      << r.arm1_relative_offset.transpose();
  EXPECT_LT((r.arm1_frame_offset - Eigen::Vector3d(0.001, 0.0, 0.0)).norm(), 0.0015)
      << r.arm1_frame_offset.transpose();
}

// A frame-corrected carry goes where the plan has it in the localize camera's frame: its
// via-points move by the carrier's frame offset, unless the offset is within a sighting's error.
TEST(Move, AFrameCorrectedCarryMovesByTheCarriersFrameOffset) {
  const Eigen::Isometry3d up =
      Eigen::Translation3d(0, 0, 0.03) *
      grasp_pose(robot::load_cell_model(robot::default_cell_path()), effector::Arm::A1,
                 robot::load_cell_model(robot::default_cell_path()).T_world_cube_home, 0.0095);
  const auto corrected = run_scenario("move_carry_frame_corrected");
  ASSERT_EQ(corrected.status, Status::Succeeded) << corrected.failure << corrected.summary;
  EXPECT_LT((corrected.arm1_tool.translation() - (up.translation() + Eigen::Vector3d(0.006, 0, 0)))
                .norm(),
            0.001);
  EXPECT_EQ(corrected.placed_in_frame_of, "none");
  const auto within = run_scenario("move_carry_within_error");
  ASSERT_EQ(within.status, Status::Succeeded) << within.failure << within.summary;
  EXPECT_LT((within.arm1_tool.translation() - up.translation()).norm(), 0.001);
  EXPECT_EQ(within.placed_in_frame_of, "arm1");
}

TEST(Reach, AContactWhileLookingIsAnUnexpectedContact) {
  for (const char* name : {"reach_look_knocked", "reach_align_knocked"}) {
    const auto r = run_scenario(name);
    EXPECT_EQ(r.status, Status::Failed) << name;
    EXPECT_EQ(r.failure_what, "unexpected_contact") << name << ": " << r.failure;
    EXPECT_TRUE(fired(r, std::string("arm1.reach:") +
                             (std::string(name) == "reach_look_knocked" ? "next_look" : "align") +
                             "->unexpected_contact"))
        << name << r.summary;
  }
}

TEST(Reach, ReachesTheGraspPoseAroundTheCubeWithoutTouchingIt) {
  const auto r = run_scenario("reach_free");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:approach->reached"));
  EXPECT_FALSE(r.arm1_holding);
  EXPECT_LT((r.cube_position - Eigen::Vector3d(0, 0, 1.2)).norm(), 1e-3);  // not pushed
}

// The slow guarded approach shortened to its last 2 cm: the same goal, still untouched, sooner.
TEST(Reach, AShortApproachReachesTheSameGoalSooner) {
  const auto full = run_scenario("reach_free");
  const auto r = run_scenario("reach_free_short_approach");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:approach->reached"));
  EXPECT_LT((r.cube_position - Eigen::Vector3d(0, 0, 1.2)).norm(), 1e-3);  // not pushed
  EXPECT_LT((r.arm1_tool.translation() - full.arm1_tool.translation()).norm(), 1e-3);
  EXPECT_LT(r.end_time, full.end_time - 0.1) << full.end_time;
}

TEST(Reach, UnexpectedContactOnApproach) {
  const auto r = run_scenario("reach_hits_displaced_cube");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_TRUE(fired(r, "arm1.reach:approach->unexpected_contact")) << r.summary;
}

TEST(Reach, UnexpectedContactInTransit) {
  const auto r = run_scenario("reach_hits_in_transit");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_TRUE(fired(r, "arm1.reach:transit->unexpected_contact")) << r.summary;
}

TEST(Reach, ExpectedContactIsFound) {
  const auto r = run_scenario("reach_touches");
  EXPECT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:approach->in_contact"));
}

TEST(Reach, NoContactWhereOneWasExpected) {
  const auto r = run_scenario("reach_touches_nothing");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "no_contact");
}

TEST(Grasp, GraspsAndLiftsTheCube) {
  const auto r = run_scenario("grasp_and_lift");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(r.arm1_holding);
  EXPECT_NEAR(r.cube_position.z(), 1.22, 0.004);
}

TEST(Grasp, GraspsWithoutLifting) {
  const auto r = run_scenario("grasp_no_lift");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.grasp:squeeze->held"));
}

// The grip holds once the pads press with the asked fraction of the grip force (after the settle
// time), so a grip that is slow to build waits for it; one that cannot reach it fails on the
// squeeze's timeout instead of waiting for ever.
TEST(Grasp, ItHoldsOnceThePadsPressWithTheGripForce) {
  const auto by_time = run_scenario("grasp_settled_by_force_0");
  const auto by_force = run_scenario("grasp_settled_by_force_0.9");
  ASSERT_EQ(by_time.status, Status::Succeeded) << by_time.failure << by_time.summary;
  ASSERT_EQ(by_force.status, Status::Succeeded) << by_force.failure;
  EXPECT_GE(by_force.end_time, by_time.end_time);
  const auto never = run_scenario("grasp_settled_by_force_1");
  EXPECT_EQ(never.status, Status::Failed);
  EXPECT_EQ(never.failure_what, "in_time") << never.failure;
}

TEST(Grasp, NothingBetweenTheJaws) {
  const auto r = run_scenario("grasp_nothing");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "nothing_between_jaws");
}

TEST(Grasp, LostContactWhileSqueezing) {
  const auto r = run_scenario("grasp_knocked_out");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_TRUE(fired(r, "arm1.grasp:squeeze->lost_contact")) << r.summary;
}

TEST(Grasp, SlipperyJawsLoseTheCubeWhileLifting) {
  const auto r = run_scenario("grasp_slides_out");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_TRUE(fired(r, "arm1.grasp:lift->lost_contact")) << r.summary;
}

TEST(Grasp, WeakGripSlipsUnderLoad) {
  const auto r = run_scenario("grasp_slips");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_TRUE(fired(r, "arm1.grasp:lift->slip")) << r.summary;
}

TEST(Turn, TurnsTheFaceAQuarterWithBothHandsOnTheCube) {
  const auto r = run_scenario("turn");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  // +pi/2 about arm2's approach axis, which points along the cube's -x: -pi/2 about the face axis.
  EXPECT_EQ(r.quarter_turns, -1);
  EXPECT_NEAR(r.face_angle, -std::numbers::pi / 2, 0.05);
}

TEST(Turn, TheLastDegreesAreTakenWithTheJawsEasedThenGrippedAgain) {
  const auto r = run_scenario("turn_eased");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  for (const char* edge : {"arm2.turn:rotate->ease", "arm2.turn:ease->settle",
                           "arm2.turn:settle->grip_again", "arm2.turn:grip_again->turned"})
    EXPECT_TRUE(fired(r, edge)) << edge << r.summary;
  EXPECT_EQ(r.quarter_turns, -1);
  EXPECT_NEAR(r.face_angle, -std::numbers::pi / 2, 0.05);
  EXPECT_TRUE(r.arm2_holding);
}

TEST(Turn, JamIsRecoveredByWiggleAndRetry) {
  const auto r = run_scenario("turn_jam_once");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm2.turn:rotate->wiggle"));
  EXPECT_TRUE(fired(r, "arm2.turn:wiggle->rotate"));
  EXPECT_EQ(r.quarter_turns, -1);
}

TEST(Turn, PersistentJamFailsAfterTheRetries) {
  const auto r = run_scenario("turn_jam_forever");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "jam_persists") << r.failure;
  EXPECT_EQ(r.quarter_turns, 0);
}

TEST(Turn, APadThatSlipsOffIsReseatedAndTheTurnEnds) {
  const auto r = run_scenario("turn_slips_in_settle");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm2.turn:settle->loosen")) << r.summary;
  EXPECT_TRUE(fired(r, "arm2.turn:regrip->rotate"));
  EXPECT_EQ(r.quarter_turns, -1);
  EXPECT_TRUE(r.arm2_holding);
}

TEST(Turn, LosingTheGripFails) {
  const auto r = run_scenario("turn_loses_grip");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "lost_grip") << r.failure;
  EXPECT_TRUE(fired(r, "arm2.turn:rotate->loosen")) << r.summary;  // it tried to re-seat first
  EXPECT_TRUE(fired(r, "arm2.turn:regrip->lost_grip")) << r.summary;
  const auto none_left = run_scenario("turn_loses_grip_no_reseat");
  EXPECT_EQ(none_left.failure_what, "lost_grip") << none_left.failure;
  EXPECT_TRUE(fired(none_left, "arm2.turn:rotate->lost_grip")) << none_left.summary;
}

TEST(Turn, ALayerKnockedOutOfTheEasedJawsIsALostGrip) {
  const auto r = run_scenario("turn_loses_layer_eased");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "lost_grip") << r.failure;
  EXPECT_TRUE(fired(r, "arm2.turn:grip_again->lost_grip")) << r.summary;
}

TEST(Turn, HaltingUnloadsTheTorqueAndIsNotAFailure) {
  const auto r = run_scenario("turn_halted");
  EXPECT_EQ(r.status, Status::Halted) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm2.turn:unload->halted"));
}

TEST(Reach, HaltingStopsTheArm) {
  const auto r = run_scenario("reach_halted");
  EXPECT_EQ(r.status, Status::Halted) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.reach:stop->halted"));
}

TEST(Grasp, HaltingOpensTheJaws) {
  const auto r = run_scenario("grasp_halted");
  EXPECT_EQ(r.status, Status::Halted) << r.failure << r.summary;
  EXPECT_TRUE(fired(r, "arm1.grasp:let_go->halted"));
  EXPECT_FALSE(r.arm1_holding);
}

TEST(Release, OpensAndRetreats) {
  const auto r = run_scenario("grasp_then_release");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_FALSE(r.arm1_holding);
  EXPECT_LT((r.cube_position - Eigen::Vector3d(0, 0, 1.2)).norm(), 0.003);  // left in the holder
}

// Opening at the gripper's fast speed lets go as cleanly (the object stays in the holder),
// sooner.
TEST(Release, OpeningFastLetsGoSooner) {
  const auto gentle = run_scenario("grasp_then_release");
  const auto r = run_scenario("grasp_then_release_fast");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  EXPECT_FALSE(r.arm1_holding);
  EXPECT_LT((r.cube_position - Eigen::Vector3d(0, 0, 1.2)).norm(), 0.003);
  EXPECT_LT(r.end_time, gentle.end_time - 0.2) << gentle.end_time;
}

TEST(Release, StuckJawsLeaveTheObjectAttached) {
  const auto r = run_scenario("release_stuck");
  EXPECT_EQ(r.status, Status::Failed);
  EXPECT_EQ(r.failure_what, "still_attached") << r.failure;
}

// The holder lifts, the other hand follows compliant with the same move as its feed-forward: the
// chain stays unloaded, and setting down ends where the support takes the cube.
TEST(Lift, BothHandsLiftTheCubeAndSetItDownWithoutLoadingTheChain) {
  const auto r = run_scenario("lift_with_both_hands");
  ASSERT_EQ(r.status, Status::Succeeded) << r.failure << r.summary;
  const double home_z = bimanip::robot::load_cell_model(bimanip::robot::default_cell_path())
                            .T_world_cube_home.translation()
                            .z();
  EXPECT_NEAR(r.highest_cube_z_m - home_z, 0.015, 0.002);
  EXPECT_TRUE(fired(r, "arm1.lift:move->lifted"));
  EXPECT_TRUE(fired(r, "arm1.lift:move->placed"));
  EXPECT_TRUE(fired(r, "arm2.lift:move->lifted"));
  EXPECT_NEAR(r.cube_position.z(), home_z, 0.003) << "the cube should be back on its support";
  EXPECT_LT(r.peak_internal_force_n, 5.0);
  EXPECT_TRUE(r.arm1_holding && r.arm2_holding);
}

// Lifting against a hand that holds still loads the chain until the holder's contact guard ends
// the lift: what the follower's compliance is for.
TEST(Lift, LiftingAgainstAStiffHandIsAnUnexpectedContact) {
  const auto r = run_scenario("lift_against_a_stiff_hand");
  ASSERT_EQ(r.status, Status::Failed) << r.summary;
  EXPECT_TRUE(fired(r, "arm1.lift:move->unexpected_contact")) << r.failure;
  EXPECT_GT(r.peak_internal_force_n, 7.0);
}

TEST(SkillCoverage, EverySkillEdgeIsTakenByOneOfTheScenarios) {
  std::set<std::string> declared, taken;
  for (auto& [name, scenario] : all_scenarios()) {
    const auto r = scenario();
    for (const auto& e : r.declared) {
      // Only the library's skills (arm1.reach, localize, ...), not the test's compositions.
      if (e.rfind("localize:", 0) == 0 || e.find(".reach:") != std::string::npos ||
          e.find(".grasp:") != std::string::npos || e.find(".turn:") != std::string::npos ||
          e.find(".release:") != std::string::npos) {
        declared.insert(e.substr(e.find('.') == std::string::npos ? 0 : e.find('.') + 1));
      }
    }
    for (const auto& e : r.fired)
      taken.insert(e.substr(e.find('.') == std::string::npos ? 0 : e.find('.') + 1));
  }
  std::vector<std::string> missing;
  for (const auto& e : declared) {
    if (!taken.count(e)) missing.push_back(e);
  }
  EXPECT_TRUE(missing.empty()) << "edges never taken: " << ::testing::PrintToString(missing);
  EXPECT_GE(declared.size(), 30u);
}

TEST(SkillLibrary, ParametersAreValidatedWhenASkillIsBuilt) {
  const auto cell = robot::load_cell_model(robot::default_cell_path());
  plant::PlantCell plant(cell);
  CellIo io(plant, cell);
  EXPECT_THROW(find_skill("reach").build(io, effector::Arm::A1, {}),
               skill::ParameterError);  // goal required
  try {
    (void)find_skill("turn").build(io, effector::Arm::A2, ParameterSet().set("angle_rad", 1.0));
    FAIL();
  } catch (const skill::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'angle_rad' = 1 is not a non-zero multiple of pi/2"),
              std::string::npos);
  }
  EXPECT_THROW(
      find_skill("grasp").build(io, effector::Arm::A1, ParameterSet().set("grip_force_n", 100.0)),
      skill::ParameterError);
  try {  // a fraction of the grip force: over 1 it could never be reached
    (void)find_skill("grasp").build(io, effector::Arm::A1,
                                    ParameterSet().set("settled_force_ratio", 1.5));
    FAIL();
  } catch (const skill::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("settled_force_ratio"), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_skill("fly"), std::invalid_argument);
  for (const auto& d : skill_library()) {
    EXPECT_NO_THROW(d.build(io, effector::Arm::A1, d.example(cell, effector::Arm::A1))->validate())
        << d.name;
  }
}
