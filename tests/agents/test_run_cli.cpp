// `bimanip run` end to end on the simulated cell: the cube localized from arm1's camera, given
// turns executed physically (at home, and through the raised turning site with transfers), a
// solved cube at the end (ground-truth check) and the outputs written; a run on a jammed cube
// names the stage that fails and keeps its partial outputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "app/cli_runner.hpp"
#include "app/symbolic_run_checks.hpp"

namespace bimanip::test {
namespace {

using ::testing::HasSubstr;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bimanip-run-test-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

int count_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST(RunCli, GivenTurnsEndSolvedWithAllOutputs) {
  const auto dir = fresh_dir("given");
  const auto r = run_cli("run --moves \"R L'\" --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("turn  1   R "));
  EXPECT_THAT(r.out, HasSubstr("turn  2   L'"));
  EXPECT_THAT(r.out, HasSubstr("— solved"));
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_TRUE(s["success"].get<bool>());
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  EXPECT_EQ(s["turns_done"], 2);
  EXPECT_EQ(s["quarter_turns_truth"], 2);
  for (const auto& t : s["turns"]) EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
  EXPECT_GT(s["sim_time_s"].get<double>(), 5.0);
  // Localized from arm1's camera near the handling pose, and what it saw agrees with the state.
  ASSERT_TRUE(s["stages"][0]["physical"].get<bool>()) << s["stages"][0].dump();
  EXPECT_LT(s["localize_error_m"].get<double>(), 0.005);
  EXPECT_GT(s["visible_facelets_checked"].get<int>(), 9);
  EXPECT_EQ(s["visible_facelets_agreed"], s["visible_facelets_checked"]);
  // Identified by the cameras alone (both eyes, and from below if the face on the post is left
  // open), right by the ground truth; the last look reads the cube whole and solved.
  EXPECT_EQ(s["identify_source"], "vision");
  const auto& readings = s["readings"];
  ASSERT_GE(readings.size(), 2U) << readings.dump();
  const auto& identify = readings[readings.size() - 2];
  EXPECT_EQ(identify["stage"], "identify");
  EXPECT_TRUE(identify["ok"].get<bool>()) << identify.dump();
  EXPECT_GE(identify["facelets_seen"].get<int>(), 45);
  EXPECT_EQ(s["identified"], s["initial_state_truth"]);
  EXPECT_EQ(s["identify_misread_facelets"], 0);
  EXPECT_EQ(readings.back()["stage"], "look");
  EXPECT_TRUE(s["final_vision_solved"].get<bool>()) << s["final_look"];
  // Identify's robot time is part of the run's, which ends with the cube back on its post.
  EXPECT_GT(s["identify_time_s"].get<double>(), 1.0);
  EXPECT_GT(s["robot_time_s"].get<double>(), s["identify_time_s"].get<double>());
  EXPECT_LT(s["robot_time_s"].get<double>(), s["sim_time_s"].get<double>());
  // Every line of the event log is JSON; skills start and end in it.
  std::ifstream events(dir / "events.jsonl");
  std::string line;
  int starts = 0, ends = 0;
  while (std::getline(events, line)) {
    const auto e = nlohmann::json::parse(line);
    starts += e["event"] == "skill_start" ? 1 : 0;
    ends += e["event"] == "skill_end" ? 1 : 0;
  }
  // One skill per plan step (a one-wrist half turn is two Turns), and the viewing moves.
  EXPECT_GE(starts, s["plan_steps"].get<int>() + 2);
  EXPECT_EQ(starts, ends);
  // 10 ms rows over the whole run, header first.
  EXPECT_GT(count_lines(dir / "wrench.csv"), static_cast<int>(s["sim_time_s"].get<double>() * 90));
  // The replay's recording (bimanip view): the cell as simulated, qpos at 25 Hz named by joint,
  // the cube's stickers ending solved, every image indexed and there, and the readings citing them.
  std::ifstream xml(dir / "cell.xml");
  std::getline(xml, line);
  EXPECT_THAT(line, HasSubstr("<mujoco"));
  std::ifstream qpos(dir / "qpos.csv");
  std::getline(qpos, line);
  EXPECT_THAT(line, testing::StartsWith("t_s,arm1_joint1,"));
  EXPECT_THAT(line, HasSubstr(",cube_free.6,"));
  // From t = 0 (the arms' tare, before the run's sim_time_s counts) to the end, 40 ms apart.
  int frames = 0;
  std::string last_frame;
  while (std::getline(qpos, line)) {
    last_frame = line;
    ++frames;
  }
  const double t_end = std::stod(last_frame.substr(0, last_frame.find(',')));
  EXPECT_NEAR(t_end, (frames - 1) * 0.04, 0.005);
  EXPECT_GE(t_end + 0.04, s["sim_time_s"].get<double>());
  std::ifstream cube(dir / "cube.csv");
  std::string last;
  while (std::getline(cube, line)) last = line;
  EXPECT_THAT(last, testing::EndsWith(",-,UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBB"));
  std::ifstream images(dir / "images.jsonl");
  int shots = 0;
  while (std::getline(images, line)) {
    const auto im = nlohmann::json::parse(line);
    EXPECT_TRUE(std::filesystem::exists(dir / im["file"].get<std::string>())) << line;
    ++shots;
  }
  EXPECT_GE(shots, 4);  // both eyes at localize and at the final look
  for (const auto& reading : readings)
    for (const auto& view : reading["views"])
      EXPECT_TRUE(std::filesystem::exists(dir / view["image"].get<std::string>())) << view.dump();
}

TEST(RunCli, TransfersThroughTheTurningSiteEndSolvedBackOnThePost) {
  // "R U": R at home by the f1 arm (a whole-cube turn on the post is not planned), then the cube
  // carried to the raised site, handed over, carried back and U turned at home.
  const auto dir = fresh_dir("transfers");
  const auto r = run_cli("run --moves \"R U\" --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_TRUE(s["solved_truth"].get<bool>());
  EXPECT_EQ(s["quarter_turns_truth"], 2);
  for (const auto& t : s["turns"]) EXPECT_TRUE(t["confirmed"].get<bool>()) << t.dump();
  const nlohmann::json plan = read_json(dir / "plan.json");
  int transfers = 0;
  for (const auto& step : plan["steps"]) transfers += step["skill"] == "Transfer" ? 1 : 0;
  EXPECT_GE(transfers, 2);
  // Released on its post at home, not dropped.
  const auto& p = s["cube_position_truth_m"];
  EXPECT_NEAR(p[0].get<double>(), 0.0, 0.005);
  EXPECT_NEAR(p[1].get<double>(), 0.0, 0.005);
  EXPECT_NEAR(p[2].get<double>(), 1.2, 0.003);
  EXPECT_GT(count_lines(dir / "truth.csv"), static_cast<int>(s["sim_time_s"].get<double>() * 9));
}

TEST(RunCli, FailedStageIsNamedAndOutputsKept) {
  // Every layer jams far beyond the turn's torque limit: the Turn sees the jam, wiggles and
  // re-seats its grip a bounded number of times, then ends the run naming the jam.
  const auto dir = fresh_dir("jammed");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "jam.yaml") << "cube: {jam_probability: 1.0, jam_breakaway_factor: 1000}\n";
  const auto r =
      run_cli("run --moves R --config " + (dir / "jam.yaml").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("FAILED:"));
  EXPECT_THAT(r.out, HasSubstr("NOT solved"));
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_FALSE(s["success"].get<bool>());
  ASSERT_TRUE(s.contains("failure"));
  EXPECT_EQ(s["failure"]["stage"], "turn 1/1 R");
  EXPECT_EQ(s["failure"]["guard"], "jam_persists");
  EXPECT_EQ(s["quarter_turns_truth"], 0);
  // For diagnosis, what touched when it stopped: the jaws still on the jammed cube.
  const nlohmann::json& contacts = s["failure"]["contacts_truth"];
  ASSERT_FALSE(contacts.empty());
  EXPECT_THAT(contacts[0]["geoms"].dump(), HasSubstr("_pad"));
  EXPECT_THAT(r.out, HasSubstr("contact:"));
  EXPECT_GT(count_lines(dir / "events.jsonl"), 0);
  // The kept event log is JSON line by line, and records the one failure the summary names.
  std::ifstream events(dir / "events.jsonl");
  std::vector<nlohmann::json> failures;
  for (std::string line; std::getline(events, line);) {
    const auto e = nlohmann::json::parse(line);
    if (e["event"] == "failure") failures.push_back(e);
  }
  ASSERT_EQ(failures.size(), 1u);
  for (const char* key : {"stage", "guard", "phase", "cause"})
    EXPECT_EQ(failures[0][key], s["failure"][key]) << key;
}

// A run that would hang ends at its wall-time budget, named, with its outputs (a campaign gives
// every run one).
TEST(RunCli, AWallTimeBudgetEndsTheRunNamed) {
  const auto dir = fresh_dir("wall");
  const auto r = run_cli("run --moves R --max-wall-time 0.2 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  const nlohmann::json s = read_json(dir / "summary.json");
  ASSERT_TRUE(s.contains("failure"));
  EXPECT_EQ(s["failure"]["guard"], "budget");
  EXPECT_THAT(s["failure"]["cause"].get<std::string>(), HasSubstr("wall time budget of 0.2 s"));
}

// A cube lying on the table (issue 16): found by the global camera, refined by an eye camera,
// picked up from above under a settled visual servo, put on the post, then the given turns.
// Seed 1's cube is taken by arm1, seed 2's by arm2 (whose carry onto the post, blended into its
// descent, once left the cube on the post's edge: it fell off when released).
TEST(RunCli, GivenTurnsOnACubeFromTheTableEndSolvedBackOnThePost) {
  for (const int seed : {1, 2}) {
    const auto dir = fresh_dir("table" + std::to_string(seed));
    const auto r = run_cli("run --cube-pose random --seed " + std::to_string(seed) +
                           " --moves \"R U\" --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json s = read_json(dir / "summary.json");
    EXPECT_TRUE(s["final_checks"]["on_post"].get<bool>()) << s["final_checks"].dump();
    std::vector<std::string> first;
    for (const auto& st : s["stages"]) {
      if (first.size() == 4) break;
      first.push_back(st["name"].get<std::string>());
      EXPECT_TRUE(st["physical"].get<bool>()) << st.dump();
    }
    EXPECT_THAT(first, ::testing::ElementsAre("find", "refine", "pick up", "localize"));
    // Against the world's ground truth (diagnosis only): the issue's centimetre, and 2 mm / 1 deg.
    const nlohmann::json& p = s["pick_up"];
    EXPECT_EQ(p["arm"].get<std::string>(), seed == 1 ? "arm1" : "arm2");
    EXPECT_LT(p["found_error_m"].get<double>(), 0.01) << p.dump();
    EXPECT_LT(p["refined_error_m"].get<double>(), 0.002) << p.dump();
    EXPECT_LT(p["refined_error_deg"].get<double>(), 1.0) << p.dump();
    EXPECT_TRUE(p["servo_settled"].get<bool>()) << p.dump();
    EXPECT_GT(p["servo_s"].get<double>(), 0.0);
  }
}

TEST(RunCli, ACubePoseNotOnTheTableIsNamed) {
  const auto dir = fresh_dir("table-bad");
  const auto high = run_cli("run --cube-pose \"-0.35 0 0.9 0 0 0\" --out " + dir.string());
  EXPECT_EQ(high.exit_code, 1) << high.out;
  EXPECT_THAT(high.out, HasSubstr("--cube-pose: the cube's centre is at z 0.9000 m"));
  const auto words = run_cli("run --cube-pose table --out " + dir.string());
  EXPECT_EQ(words.exit_code, 1) << words.out;
  EXPECT_THAT(words.out, HasSubstr("--cube-pose: expected post, random or 6 numbers"));
}

TEST(RunCli, SymbolicJobStillVerifies) { expect_symbolic_run_verifies(5); }

}  // namespace
}  // namespace bimanip::test
