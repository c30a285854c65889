#include "app/sim_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "app/cube_view_reader.hpp"
#include "app/pick_up_setup.hpp"
#include "app/run_progress.hpp"
#include "app/run_recording.hpp"
#include "app/run_summary_plot.hpp"
#include "app/run_video.hpp"
#include "app/sim_config_loading.hpp"
#include "app/sticker_grid_localizer.hpp"
#include "app/transit_check.hpp"
#include "bimanip/agents/cube_task.hpp"
#include "bimanip/agents/lock_step.hpp"
#include "bimanip/common/clock.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/planning/joint_path_planner.hpp"
#include "bimanip/robot/arm_kinematics.hpp"
#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/planning_scene.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/vision/cube_localizer.hpp"

namespace bimanip::app {
namespace {

// The scramble: face turns that take the solved cube to the seed's uniformly random state.
std::vector<cube::FaceTurn> scramble_for(const cube::CubieCube& target,
                                         cube::TwoPhaseSolver& solver) {
  cube::SolveOptions so;
  so.target_length = so.max_length;
  so.time_limit_ms = 1000;
  return cube::inverse(solver.solve(target, so).turns);
}

// arm1's eye-in-hand camera 0.3 m from the cube, up and to the side, so three faces show.
agents::ViewPoint eye_view(const robot::CellModel& model, effector::Arm arm) {
  if (auto q = robot::default_cube_view_joints(model, arm))
    return {std::string(effector::name(arm)) + "_eye", arm, *q, {}};
  return {};  // the global camera
}

// The views from below that identify takes when the face on the post is left open, each reached
// from the arm's view from above by a path planned in the planning scene (a joint-space line
// between the two could sweep the jaws through the cube), free of the other arm at both of its
// views, since both arms move at once. None if either arm has no such view or path (identify
// then refuses an open reading by name).
std::vector<agents::ViewPoint> low_views(const robot::CellModel& model, const sim::SimConfig& world,
                                         const std::array<agents::ViewPoint, 2>& above,
                                         const std::function<void(const std::string&)>& print) {
  std::array<std::optional<effector::JointVector>, 2> below{
      robot::low_cube_view_joints(model, effector::Arm::A1),
      robot::low_cube_view_joints(model, effector::Arm::A2)};
  if (!above[0].q || !above[1].q || !below[0] || !below[1]) return {};
  // A transit far from any contact: 20 mm of clearance, so that the executed trajectory's
  // deviation from the planned one (seed 264 at 5 mm: a jaw tipped the cube off its post) stays
  // clear of the cube.
  sim::PlanningSceneOptions clear;
  clear.padding_m = 0.02;
  clear.boxes = world.obstacles;  // the cell's fixed boxes and its table, as the run knows them
  clear.table = world.table;
  sim::PlanningScene scene(model, clear);
  planning::JointPathPlanner planner(scene);
  std::vector<agents::ViewPoint> views;
  std::string line;
  for (const effector::Arm arm : {effector::Arm::A1, effector::Arm::A2}) {
    const auto i = static_cast<std::size_t>(index(arm));
    const effector::Arm other = arm == effector::Arm::A1 ? effector::Arm::A2 : effector::Arm::A1;
    // Planned with the other arm at one of its two views and re-checked with it at the other,
    // both ways round, a fresh tree each time.
    planning::PathResult p;
    std::string why;
    for (int attempt = 0; attempt < 4; ++attempt) {
      const bool up = attempt % 2 == 0;
      scene.set_joint_positions(other, up ? *above[1 - i].q : *below[1 - i]);
      p = planner.plan({arm, *above[i].q, *below[i]});
      if (!p.success) {
        why = p.failure;
        continue;
      }
      scene.set_joint_positions(other, up ? *below[1 - i] : *above[1 - i].q);
      if (!planning::first_collision(scene, arm, p.path, planning::PlannerOptions{}.check_step_m,
                                     planning::PlannerOptions{}.check_step_rad))
        break;
      why = "every path found meets the other arm at one of its views";
      p.success = false;
    }
    if (!p.success) {
      print(fmt::format("plan:      no view from below for {}: {}", effector::name(arm), why));
      return {};
    }
    line += fmt::format("{}{} {} via-points ({:.0f} ms)", line.empty() ? "" : ", ",
                        effector::name(arm), p.path.size() - 2, p.planning_ms);
    views.push_back({std::string(effector::name(arm)) + "_eye", arm, *below[i],
                     std::vector<effector::JointVector>(p.path.begin() + 1, p.path.end() - 1)});
  }
  print("plan:      views from below planned: " + line);
  return views;
}

// Facelets of `read` that differ from `truth` (null when nothing was read).
nlohmann::json misread_facelets(const std::string& read, const std::string& truth) {
  if (read.size() != truth.size()) return nullptr;
  int n = 0;
  for (std::size_t i = 0; i < read.size(); ++i) n += read[i] != truth[i] ? 1 : 0;
  return n;
}

// When the last stage of that name ended (null if none ran).
nlohmann::json stage_end(const agents::CubeTaskReport& r, const std::string& name) {
  nlohmann::json t = nullptr;
  for (const auto& s : r.stages)
    if (s.name == name) t = s.t_end_s;
  return t;
}

nlohmann::json stages_json(const agents::CubeTaskReport& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& s : r.stages)
    a.push_back({{"name", s.name},
                 {"t_start_s", s.t_start_s},
                 {"t_end_s", s.t_end_s},
                 {"physical", s.physical},
                 {"detail", s.detail}});
  return a;
}

nlohmann::json turns_json(const agents::PlanExecution* e) {
  nlohmann::json a = nlohmann::json::array();
  if (e == nullptr) return a;
  for (const auto& t : e->turns())
    a.push_back({{"index", t.index},
                 {"move", t.move},
                 {"turner", index(t.turner) + 1},
                 {"planned_rad", t.planned_rad},
                 {"measured_rad", t.measured_rad},
                 {"peak_turn_torque_nm", t.peak_turn_torque_nm},
                 {"peak_internal_force_n", t.peak_internal_force_n},
                 {"width_change_m", t.width_change_m},
                 {"jams_detected", t.jams_detected},
                 {"jams_recovered", t.jams_recovered},
                 {"t_start_s", t.t_start_s},
                 {"t_end_s", t.t_end_s},
                 {"confirmed", t.confirmed}});
  return a;
}

// The worst of the turns and the jams, as the limits read them.
nlohmann::json turn_limits_json(const agents::PlanExecution* e) {
  double force = 0, torque = 0;
  int detected = 0, recovered = 0;
  if (e != nullptr)
    for (const auto& t : e->turns()) {
      force = std::max(force, t.peak_internal_force_n);
      torque = std::max(torque, t.peak_turn_torque_nm);
      detected += t.jams_detected;
      recovered += t.jams_recovered;
    }
  return {{"peak_internal_force_n", force},
          {"peak_turn_torque_nm", torque},
          {"jams_detected", detected},
          {"jams_recovered", recovered}};
}

// Each skill's executed time (summed over the arms), and the time both arms were busy at once.
nlohmann::json skill_times_json(const agents::SkillTimes& t) {
  nlohmann::json skills = nlohmann::json::object();
  for (const auto& [name, k] : t.by_skill())
    skills[name] = {{"count", k.count}, {"arm_s", k.arm_s}};
  return {{"skills", skills}, {"both_arms_s", t.both_arms_s()}, {"phases_s", t.phases_s()}};
}

// The pick-up's two localize steps against where the world put the cube (diagnosis only: the run
// never reads it), and what it did.
nlohmann::json pick_up_json(const agents::PickUpReport& r, const Eigen::Isometry3d& truth) {
  const auto xyz = [](const Eigen::Vector3d& p) { return nlohmann::json{p.x(), p.y(), p.z()}; };
  nlohmann::json j = {{"start_position_truth_m", xyz(truth.translation())},
                      {"refine_camera", r.refine_camera}};
  if (r.found) {
    j["found_position_m"] = xyz(*r.found);
    j["found_error_m"] = (*r.found - truth.translation()).norm();
  }
  if (r.refined) {
    j["refined_position_m"] = xyz(r.refined->translation());
    j["refined_error_m"] = (r.refined->translation() - truth.translation()).norm();
    j["refined_error_deg"] =
        Eigen::AngleAxisd(truth.linear().transpose() * r.refined->linear()).angle() * 180 / M_PI;
  }
  if (r.plan) {
    j["arm"] = effector::name(r.plan->arm);
    j["grasp"] = task::grasp_name(r.plan->grasp);
    j["orientation_on_post"] = r.plan->orientation;
  }
  j["servo_settled"] = r.looks.servo_settled > 0;
  j["servo_s"] = r.looks.servo_s;
  return j;
}

nlohmann::json looks_json(const agents::PlanExecution* e) {
  const agents::LookCounts l = e != nullptr ? e->looks() : agents::LookCounts{};
  return {{"sighted", l.sighted},
          {"looked_again", l.looked_again},
          {"not_sighted", l.not_sighted},
          {"out_of_reach", l.out_of_reach}};
}

// The independent final check, from the simulator's ground truth (and the run's own look): solved,
// every layer locked within 2 degrees of its quarter, the cube back on its post (resting at most
// 10 mm from where it started, the post 16 mm wide under a 57 mm cube), and the last look reading
// the cube solved. The exit code takes the first three; vision's verdict is
// reported beside them.
struct FinalChecks {
  bool solved = false, layers_aligned = false, on_post = false, final_look_agrees = false;
  double worst_layer_deg = 0.0, post_distance_m = 0.0;
  [[nodiscard]] bool passed() const { return solved && layers_aligned && on_post; }
};

FinalChecks final_checks(const sim::CubeTruth& truth, const Eigen::Isometry3d& start,
                         const agents::CubeTaskReport& report) {
  FinalChecks c;
  c.solved = truth.state == cube::CubieCube();
  for (double a : truth.layer_angle_rad)
    c.worst_layer_deg = std::max(c.worst_layer_deg, std::abs(a) * 180 / M_PI);
  c.layers_aligned = truth.turning_face < 0 && c.worst_layer_deg <= 2.0;
  const Eigen::Vector3d d = truth.T_world_cube.translation() - start.translation();
  c.post_distance_m = d.norm();
  c.on_post = d.head<2>().norm() <= 0.010 && std::abs(d.z()) <= 0.002;
  c.final_look_agrees = report.final_vision_solved.value_or(
      report.final_faces_seen > 0 && report.final_faces_uniform == report.final_faces_seen);
  return c;
}

class WrenchCsv {
 public:
  WrenchCsv(const std::filesystem::path& path, int every) : out_(path), every_(every) {
    if (!out_) throw std::runtime_error("cannot write '" + path.string() + "'");
    out_ << "t_s";
    for (const char* kind : {"", "applied_"})
      for (const char* arm : {"arm1", "arm2"})
        for (const char* c : {"fx", "fy", "fz", "tx", "ty", "tz"})
          out_ << ',' << arm << '_' << kind << c;
    out_ << ",arm1_width_m,arm2_width_m\n";
  }
  // The raw readings (F_s), then what the controllers make of them: the wrench each arm applies,
  // in its tool frame, bias and payload removed (what the guards read).
  void sample(const effector::CellHardware& hw, skill::library::CellIo& io) {
    if (n_++ % every_ != 0) return;
    out_ << fmt::format("{:.3f}", hw.time_s());
    const auto row = [this](const effector::Wrench& w) {
      out_ << fmt::format(",{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f}", w.force.x(), w.force.y(),
                          w.force.z(), w.torque.x(), w.torque.y(), w.torque.z());
    };
    for (effector::Arm a : effector::kArms) row(hw.read(a).wrist);
    for (effector::Arm a : effector::kArms) row(io.controller(a).applied_wrench_tool());
    for (effector::Arm a : effector::kArms)
      out_ << fmt::format(",{:.5f}", hw.read(a).gripper.width_m);
    out_ << '\n';
  }
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
  int every_;
  long long n_ = 0;
};

// The simulator's ground truth over time, for diagnosis only (the run never reads it): where the
// cube is, which layer is free and how far each layer stands from its locked position.
class TruthCsv {
 public:
  TruthCsv(const std::filesystem::path& path, const sim::SimCell& cell, int every)
      : out_(path), cell_(cell), every_(every) {
    if (!out_) throw std::runtime_error("cannot write '" + path.string() + "'");
    out_ << "t_s,x_m,y_m,z_m,qw,qx,qy,qz,turning_face,quarter_turns";
    for (const char f : std::string_view("URFDLB")) out_ << ",angle_" << f << "_deg";
    out_ << '\n';
  }
  void sample() {
    if (n_++ % every_ != 0) return;
    const sim::CubeTruth t = cell_.cube_truth();
    const Eigen::Vector3d p = t.T_world_cube.translation();
    const Eigen::Quaterniond q(t.T_world_cube.linear());
    out_ << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{},{}",
                        cell_.time_s(), p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(),
                        t.turning_face < 0 ? '-' : "URFDLB"[t.turning_face],
                        t.completed_quarter_turns);
    for (const double a : t.layer_angle_rad) out_ << fmt::format(",{:.1f}", a * 180 / M_PI);
    out_ << '\n';
  }
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
  const sim::SimCell& cell_;
  int every_;
  long long n_ = 0;
};

}  // namespace

int run_simulated(const SimRunOptions& o, std::ostream& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = common::process_cpu_s();
  const std::filesystem::path dir(o.out_dir);
  std::filesystem::create_directories(dir);
  std::ofstream events(dir / "events.jsonl");
  if (!events) throw std::runtime_error("cannot write '" + (dir / "events.jsonl").string() + "'");
  WrenchCsv wrench(dir / "wrench.csv", std::max(1, o.wrench_every));

  const std::string cell_path = o.cell_path.empty() ? robot::default_cell_path() : o.cell_path;
  const robot::CellModel model = robot::load_cell_model(cell_path);
  sim::SimConfig config = load_sim_config_with_faults(o.config_path, o.faults_path);
  config.seed = o.seed;
  set_cube_pose(config, o.cube_pose, o.seed, model.cube_size_m);
  cube::TwoPhaseSolver solver;
  const std::vector<cube::FaceTurn> given = cube::to_face_turns(cube::parse_moves(o.moves));
  const cube::CubieCube target = given.empty() ? cube::random_cube(o.seed) : cube::CubieCube();
  const std::vector<cube::FaceTurn> scramble =
      given.empty() ? scramble_for(target, solver) : cube::inverse(given);
  cube::CubieCube scrambled;
  for (const cube::FaceTurn t : scramble) cube::apply(scrambled, t);
  sim::SimCell cell(model, config);
  cell.scramble(scramble);
  std::optional<RunVideo> video;  // started before the run: a missing ffmpeg fails at once
  if (!o.video_path.empty())
    video.emplace(cell,
                  RunVideoOptions{o.video_path, o.video_speed, o.video_width, o.video_height});
  RunProgress progress(out, o.terminal);
  out << "world:     seed " << o.seed << ", cube scrambled by " << cube::format_moves(scramble)
      << '\n';
  if (config.cube.T_world_cube) {  // the world's set-up, as the config gives it (never the run's)
    const Eigen::Isometry3d& T = *config.cube.T_world_cube;
    const Eigen::Vector3d d = T.translation() - model.T_world_cube_home.translation();
    out << fmt::format(
        "world:     cube placed at ({:.4f} {:.4f} {:.4f}) m, {:.1f} mm and {:.2f} deg from the "
        "handling pose\n",
        T.translation().x(), T.translation().y(), T.translation().z(), 1000 * d.norm(),
        Eigen::AngleAxisd(model.T_world_cube_home.linear().transpose() * T.linear()).angle() * 180 /
            M_PI);
  }

  TruthCsv truth_log(dir / "truth.csv", cell, 10 * std::max(1, o.wrench_every));
  RunRecording recording(dir, cell);  // for `bimanip view`: cell.xml, qpos.csv, cube.csv, images/
  skill::library::CellIo io(recording, model);
  // Reach's look corrects millimetres (half a degree of base error is 11 mm at the cube) with the
  // sighted centre only: a face seen face-on from 0.3 m gives it to about 1 mm, its tilt to about
  // 2 degrees, which must not refuse the sighting. The hand knows the cube's pose to about a
  // degree, which tells the planar fit's mirror solution (tens of degrees off) apart.
  vision::LocalizeOptions look_options;
  look_options.max_position_error_m = 0.0035;
  look_options.max_angle_error_rad = 8.0 * M_PI / 180.0;
  look_options.expected_gate_rad = 8.0 * M_PI / 180.0;
  StickerGridLocalizer eye_localizer{vision::CubeGeometry(model.cube_size_m), look_options};
  io.set_localizer(&eye_localizer);  // Reach's look before each approach
  io.initialize();
  agents::CubeTaskConfig tc;
  // Localize, identify and the final look: both eye-in-hand cameras, from either side.
  CubeViewReader reader(vision::CubeGeometry(model.cube_size_m), dir,
                        [&recording](const std::string& c) { return recording.last_image(c); });
  tc.localize = [&reader](const effector::Image& image, const effector::CameraInfo& camera) {
    return reader.add(image, camera, false);
  };
  tc.read_view = tc.localize;
  // After the plan the cube stands near where it was seen, in any of the 24 orientations.
  tc.look = [&reader](const effector::Image& image, const effector::CameraInfo& camera) {
    return reader.add(image, camera, true);
  };
  tc.view = eye_view(model, effector::Arm::A1);
  if (tc.view.q)
    if (agents::ViewPoint other = eye_view(model, effector::Arm::A2); other.q) {
      tc.other_views.push_back(other);
      tc.more_views = [&model, &config, &progress, above = std::array{tc.view, other},
                       seed = o.seed] {
        planning::seed_planner_rng(seed);
        return low_views(model, config, above,
                         [&progress](const std::string& l) { progress.print(l); });
      };
    }
  tc.assume_home = o.no_localize;
  tc.given_moves = given;
  if (o.no_localize) {  // development: no images, so the scramble stands in (not physical)
    tc.identify = [scrambled] { return scrambled; };
    tc.identify_source = "the scramble this run applied (--no-localize: no images)";
  } else {
    tc.read_cube = [&reader](const std::string& stage) { return reader.read(stage); };
    tc.identify_source = "vision";
  }
  tc.print = [&progress](const std::string& line) { progress.print(line); };
  tc.execution.turn_control = o.turn_control;
  planning::seed_planner_rng(o.seed);  // a rerouted transit reproduces with its seed
  TransitCheck transit_check(model, config.obstacles, config.table);
  tc.execution.transit_checker = [&transit_check](const agents::TransitQuery& q) {
    return transit_check(q);
  };
  tc.strategy = o.strategy;
  const task::PlannerConfig planner_config =
      task::load_planner_config(task::default_planner_config_path());
  std::optional<agents::PickUpTask> pick_up;  // the cube starts on the table: brought to the post
  if (config.cube.on_table) {
    agents::PickUpTaskConfig pc =
        pick_up_config(model, *config.table, tc.execution, planner_config.pre_grasp_offset_m);
    pc.print = tc.print;
    tc.pick_up = &pick_up.emplace(io, std::move(pc));
  }
  agents::CubeTask task(io, planner_config, solver, tc);
  agents::LockStepOptions lo;
  lo.max_sim_time_s = o.max_sim_time_s;
  lo.max_wall_time_s = o.max_wall_time_s;
  agents::LockStep system(io, task, lo);
  system.log().stream_to(&events);
  recording.follow(system.log());
  system.edp().set_sampler([&](const effector::CellHardware& hw) {
    wrench.sample(hw, io);
    truth_log.sample();
    task.sample(hw);
    progress.sample(hw.time_s(), system.log(), task.execution());
    if (video) video->sample(progress.caption(hw.time_s()));
  });
  const double sim0 = cell.time_s();
  const agents::MpResult& result = system.run();
  const double sim_s = cell.time_s() - sim0;
  wrench.flush();
  truth_log.flush();
  recording.flush();
  progress.clear();
  const nlohmann::json video_record = video ? video->finish() : nlohmann::json();

  // The independent final check: the simulator's ground truth, never used by the run itself.
  const sim::CubeTruth truth = cell.cube_truth();
  // The post's pose: where the cube started on it, or the handling pose it is brought to.
  const Eigen::Isometry3d post = config.cube.on_table
                                     ? model.T_world_cube_home
                                     : config.cube.T_world_cube.value_or(model.T_world_cube_home);
  const FinalChecks checks = final_checks(truth, post, task.report());
  const bool solved = checks.solved;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = common::process_cpu_s() - cpu0;
  if (result.failure) {
    out << "FAILED:    " << result.failure->to_string() << '\n';
    for (const sim::ContactTruth& c : cell.contacts())  // diagnosis: what touched at the end
      out << fmt::format("contact:   {} / {}: {:.1f} N (ground truth)\n", c.geom1, c.geom2,
                         c.normal_force_n);
  }
  out << "check:     ground truth (independent of the run): " << truth.shown_facelets << " — "
      << (solved ? "solved" : "NOT solved") << ", " << truth.completed_quarter_turns
      << " quarter turns done\n";
  out << fmt::format(
      "check:     layers {} (worst {:.2f} deg), cube {} ({:.1f} mm from the post's pose), final "
      "look {}\n",
      checks.layers_aligned ? "locked and aligned" : "NOT locked and aligned",
      checks.worst_layer_deg, checks.on_post ? "on its post" : "NOT on its post",
      1000 * checks.post_distance_m, checks.final_look_agrees ? "agrees" : "does not agree");
  out << fmt::format(
      "time:      sim {:.2f} s, wall {:.2f} s, CPU {:.2f} s, real-time factor "
      "{:.2f} (wall) / {:.2f} (CPU)\n",
      sim_s, wall_s, cpu_s, sim_s / wall_s, sim_s / cpu_s);
  if (video) out << RunVideo::describe(video_record) << '\n';

  const agents::CubeTaskReport& r = task.report();
  const std::string initial_facelets = cube::to_facelets(scrambled);
  nlohmann::json summary = {
      {"seed", o.seed},
      {"scramble", cube::format_moves(scramble)},
      {"stages", stages_json(r)},
      {"identified", r.identified},
      {"identify_source", tc.identify_source},
      {"visible_facelets_checked", r.visible_checked},
      {"visible_facelets_agreed", r.visible_agreed},
      {"readings", reader.record()},
      // Diagnosis only: the state the world started in, and how many facelets identify got wrong.
      {"initial_state_truth", initial_facelets},
      {"identify_misread_facelets", misread_facelets(r.identified, initial_facelets)},
      {"solution", cube::format_moves(r.solution)},
      {"plan_strategy", tc.strategy},
      {"plan_steps", r.plan_steps},
      {"plan_estimated_s", r.plan_estimated_s},
      {"robot_time_estimated_s", r.robot_time_estimated_s},
      {"plan_model_estimated_s", r.plan_model_s},
      {"plan_estimated_by_skill_s", r.plan_estimated_by_skill_s},
      // Sim time from the start: the cube's state known (localize and identify, with their
      // viewing motions), and the cube back on its post (the last release of the plan).
      {"identify_time_s", stage_end(r, "identify")},
      {"robot_time_s", stage_end(r, "execute")},
      {"time_by_skill", skill_times_json(r.skill_times)},
      {"turns", turns_json(task.execution())},
      {"turns_done", task.execution() ? task.execution()->turns().size() : 0},
      {"turn_limits", turn_limits_json(task.execution())},
      {"reach_looks", looks_json(task.execution())},
      // Transits sent around the other arm or the cube (the plan's path met them where they
      // stood), and RRT-Connect's computing time for them.
      {"carries_rerouted", task.execution() != nullptr ? task.execution()->carries_rerouted() : 0},
      {"reaches_rerouted", task.execution() != nullptr ? task.execution()->reaches_rerouted() : 0},
      {"releases_rerouted",
       task.execution() != nullptr ? task.execution()->releases_rerouted() : 0},
      {"transit_planning_ms", transit_check.planning_ms()},
      // Reach routes run during the other arm's carry, and those kept for after it.
      {"routes_during_carry",
       task.execution() != nullptr ? task.execution()->routes_during_carry() : 0},
      {"routes_after_carry",
       task.execution() != nullptr ? task.execution()->routes_after_carry() : 0},
      {"final_look", r.final_look},
      {"final_vision_solved",
       r.final_vision_solved ? nlohmann::json(*r.final_vision_solved) : nlohmann::json()},
      {"final_state_truth", truth.shown_facelets},
      {"quarter_turns_truth", truth.completed_quarter_turns},
      {"cube_position_truth_m",
       {truth.T_world_cube.translation().x(), truth.T_world_cube.translation().y(),
        truth.T_world_cube.translation().z()}},
      {"solved_truth", solved},
      {"final_checks",
       {{"solved", checks.solved},
        {"layers_aligned", checks.layers_aligned},
        {"worst_layer_deg", checks.worst_layer_deg},
        {"on_post", checks.on_post},
        {"post_distance_m", checks.post_distance_m},
        {"final_look_agrees", checks.final_look_agrees}}},
      {"success", result.success && checks.passed()},
      {"sim_time_s", sim_s},
      {"wall_time_s", wall_s},
      {"cpu_time_s", cpu_s},
      {"real_time_factor_wall", sim_s / wall_s},
      {"real_time_factor_cpu", sim_s / cpu_s},
      {"macro_steps", system.macro_steps()}};
  if (video) summary["video"] = video_record;
  if (pick_up) summary["pick_up"] = pick_up_json(pick_up->report(), *config.cube.T_world_cube);
  if (r.localized) {
    const Eigen::Vector3d p = r.localized->translation();
    summary["localized_position_m"] = {p.x(), p.y(), p.z()};
    summary["localize_error_m"] = r.localize_error_m;
    summary["localize_error_rad"] = r.localize_error_rad;
  }
  if (result.failure) {
    const auto& f = *result.failure;
    summary["failure"] = {{"t_s", f.t_s},         {"stage", f.stage}, {"phase", f.phase},
                          {"process", f.process}, {"skill", f.skill}, {"guard", f.guard},
                          {"cause", f.cause}};
    // Diagnosis only: what touched what when the run stopped (the simulator's contacts).
    nlohmann::json contacts = nlohmann::json::array();
    for (const sim::ContactTruth& c : cell.contacts())
      contacts.push_back({{"geoms", {c.geom1, c.geom2}},
                          {"distance_m", c.distance_m},
                          {"normal_force_n", c.normal_force_n}});
    summary["failure"]["contacts_truth"] = contacts;
  }
  std::ofstream(dir / "summary.json") << summary.dump(2) << '\n';
  if (!r.plan.is_null()) std::ofstream(dir / "plan.json") << r.plan.dump(2) << '\n';
  try {  // a picture of the summary, not part of the run: without gnuplot, a warning
    write_run_summary_plot(dir, summary, system.log().lines());
  } catch (const std::exception& e) {
    out << "warning:   no summary.png: " << e.what() << '\n';
  }
  return result.success && checks.passed() ? 0 : 3;
}

}  // namespace bimanip::app
