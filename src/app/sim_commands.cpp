// Simulated-cell sub-commands: `sim-turn` (the closed-chain face turn under pure position
// control), `sim-render` (a camera image of the cell) and `bench sim` (throughput figures).

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "app/closed_chain_bench.hpp"
#include "app/commands.hpp"
#include "app/ppm_image.hpp"
#include "app/sim_config_loading.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_bench.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/sim/two_hand_turn.hpp"

namespace bimanip::app {
namespace {

struct CellOptions {
  std::string cell_path = robot::default_cell_path();
  std::string config_path;
};

void add_cell_options(CLI::App* sub, CellOptions& o) {
  sub->add_option("--cell", o.cell_path, "robot model YAML (default: config/cell.yaml)");
  sub->add_option("--config", o.config_path,
                  "sim config YAML: seed, cube, faults (default: nominal)");
}

nlohmann::json to_json(const sim::TurnPhaseStats& s) {
  return {{"peak_force_n", s.peak_force_n},
          {"rms_force_n", s.rms_force_n},
          {"peak_torque_nm", s.peak_torque_nm},
          {"peak_force_per_arm_n", s.peak_force_per_arm_n}};
}

void add_sim_turn(CLI::App& app) {
  auto* sub = app.add_subcommand("sim-turn",
                                 "Turn the cube's R face with both grippers closed, pure joint "
                                 "position control; print the wrist forces");
  auto o = std::make_shared<CellOptions>();
  auto error_mm = std::make_shared<double>(0.0);
  auto error_deg = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  add_cell_options(sub, *o);
  sub->add_option("--error-mm", *error_mm,
                  "arm2 base calibration error along x, mm (overrides the config)");
  sub->add_option("--error-deg", *error_deg,
                  "arm2 base calibration error in yaw, degrees (overrides the config)");
  sub->add_flag("--json", *json, "print one JSON object");
  on_run(sub, [=] {
    const robot::CellModel model = robot::load_cell_model(o->cell_path);
    sim::SimConfig config = load_sim_config_with_faults(o->config_path);
    if (*error_mm != 0.0 || *error_deg != 0.0) {
      config.faults.base_error.arm = effector::Arm::A2;
      config.faults.base_error.position_m = Eigen::Vector3d(*error_mm / 1000.0, 0, 0);
      config.faults.base_error.rpy_rad = Eigen::Vector3d(0, 0, *error_deg * M_PI / 180.0);
    }
    sim::SimCell cell(model, config);
    const sim::PositionTurnResult r =
        sim::position_controlled_turn(cell, sim::plan_r_turn_grasp(model, model.T_world_cube_home));
    const auto& e = config.faults.base_error;
    if (*json) {
      const nlohmann::json j = {
          {"controller", "position"},
          {"base_error",
           {{"arm", effector::name(e.arm)},
            {"position_m", {e.position_m.x(), e.position_m.y(), e.position_m.z()}},
            {"rpy_rad", {e.rpy_rad.x(), e.rpy_rad.y(), e.rpy_rad.z()}}}},
          {"completed", r.completed},
          {"grasp", to_json(r.grasp)},
          {"turn", to_json(r.turn)}};
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << "base error of " << effector::name(e.arm) << ": " << e.position_m.norm() * 1000
                << " mm, " << e.rpy_rad.norm() * 180 / M_PI << " deg\n"
                << "grasp: peak internal force " << r.grasp.peak_force_n << " N, peak torque "
                << r.grasp.peak_torque_nm << " N m\n"
                << "turn:  peak internal force " << r.turn.peak_force_n << " N (rms "
                << r.turn.rms_force_n << "), peak torque " << r.turn.peak_torque_nm << " N m\n"
                << "turn completed: " << (r.completed ? "yes" : "no") << '\n';
    }
    return r.completed ? 0 : 3;
  });
}

void add_sim_render(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sim-render", "Render one camera of the simulated cell (headless) to a PPM image");
  auto o = std::make_shared<CellOptions>();
  auto camera = std::make_shared<std::string>("global");
  auto out = std::make_shared<std::string>();
  add_cell_options(sub, *o);
  sub->add_option("--camera", *camera, "global, cell, closeup (the video's), arm1_eye or arm2_eye");
  sub->add_option("--out", *out, "output file (.ppm)")->required();
  on_run(sub, [=] {
    sim::SimCell cell(robot::load_cell_model(o->cell_path),
                      load_sim_config_with_faults(o->config_path));
    effector::CameraInfo info;
    write_ppm(*out, cell.capture(*camera, &info));
    std::cout << "wrote " << *out << " (" << info.intrinsics.width << "x" << info.intrinsics.height
              << ", fx " << info.intrinsics.fx << ")\n";
    return 0;
  });
}

void add_bench_sim(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "sim", "Simulated cell throughput (x real time, one core) and render fps");
  auto json = std::make_shared<bool>(false);
  auto no_render = std::make_shared<bool>(false);
  auto cell_path = std::make_shared<std::string>(robot::default_cell_path());
  sub->add_flag("--json", *json, "print one JSON object");
  sub->add_flag("--no-render", *no_render, "skip the rendering figures");
  sub->add_option("--cell", *cell_path, "robot model YAML");
  on_run(sub, [=] {
    const robot::CellModel model = robot::load_cell_model(*cell_path);
    const sim::SimBenchFigures f = sim::run_sim_bench(model, !*no_render);
    // The whole cell: both arms, cube, sensors, the control programs and the skills of a face
    // turn (reach, grasp, turn, release), no rendering.
    const ClosedChainRun cell = run_closed_chain(model, sim::SimConfig{}, {0.0, 0.0},
                                                 skill::library::TurnControl::PositionForce);
    const double cell_x = cell.cpu_s > 0 ? cell.sim_s / cell.cpu_s : 0.0;
    if (*json) {
      nlohmann::json j = nlohmann::json::parse(sim::to_json(f));
      j["face_turn_with_skills"] = {{"sim_s", cell.sim_s},
                                    {"cpu_s", cell.cpu_s},
                                    {"x_realtime", cell_x},
                                    {"completed", cell.completed}};
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << "free motion: " << f.free_motion_x_realtime << "x real time\n"
                << "two-hand turn: " << f.turn_x_realtime << "x real time (" << f.turn_contacts
                << " contacts)\n"
                << "face turn with controllers and skills: " << cell_x << "x real time ("
                << cell.sim_s << " s simulated)\n"
                << "render 640x480: global " << f.render_fps_global << " fps, eye "
                << f.render_fps_eye << " fps\n";
    }
    return 0;
  });
}

nlohmann::json to_json(const ClosedChainRun& r) {
  return {{"peak_force_n", r.closed.peak_force_n},
          {"rms_force_n", r.closed.rms_force_n},
          {"peak_torque_nm", r.closed.peak_torque_nm},
          {"completed", r.completed},
          {"status", std::string(skill::to_string(r.result.status))},
          {"wiggles", r.result.wiggles},
          {"jams", r.jams},
          {"x_realtime", r.cpu_s > 0 ? r.sim_s / r.cpu_s : 0.0},
          {"failure", r.result.failure}};
}

// What the calibration error is and why it loads the closed chain (or not).
nlohmann::json to_json(const ChainError& e) {
  return {{"arm", "arm2"},
          {"position_mm", e.position_mm},
          {"position_axis", "base x (along the turner's approach)"},
          {"angle_deg", e.angle_deg},
          {"angle_axis", to_string(e.angle_axis)},
          {"effect", std::string(chain_effect(e.angle_axis))}};
}

void add_bench_closed_chain(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "closed-chain",
      "Internal wrist forces of the two-hand R turn with a base calibration error: pure position "
      "control against position-force control (the skill library on the simulated cell)");
  auto o = std::make_shared<CellOptions>();
  auto error = std::make_shared<ChainError>();
  auto axis = std::make_shared<std::string>(to_string(error->angle_axis));
  auto json = std::make_shared<bool>(false);
  auto plots = std::make_shared<std::string>();
  add_cell_options(sub, *o);
  sub->add_option("--error-mm", error->position_mm,
                  "arm2 base error along its x, mm (default -2: away from the cube)")
      ->check(CLI::Range(-20.0, 20.0));
  sub->add_option("--error-deg", error->angle_deg, "arm2 base angle error, degrees (default 0.5)")
      ->check(CLI::Range(-5.0, 5.0));
  sub->add_option("--error-axis", *axis,
                  "base axis of the angle error: pitch (default; loads the chain), roll or yaw "
                  "(the jaws absorb the offset they make)")
      ->check(CLI::IsMember({"roll", "pitch", "yaw"}));
  sub->add_flag("--json", *json, "print one JSON object");
  sub->add_option("--plots", *plots,
                  "also write the calibration sweep and the turner's wrench plots (PNG + CSV) "
                  "into this directory");
  on_run(sub, [=] {
    const robot::CellModel model = robot::load_cell_model(o->cell_path);
    const sim::SimConfig config = load_sim_config_with_faults(o->config_path);
    error->angle_axis = parse_base_axis(*axis);
    const ClosedChainRun p =
        run_closed_chain(model, config, *error, skill::library::TurnControl::Position);
    const ClosedChainRun f =
        run_closed_chain(model, config, *error, skill::library::TurnControl::PositionForce);
    std::vector<std::string> files;
    if (!plots->empty()) files = write_closed_chain_plots(model, config, error->angle_axis, *plots);
    const double ratio =
        f.closed.peak_force_n > 0 ? p.closed.peak_force_n / f.closed.peak_force_n : 0.0;
    if (*json) {
      nlohmann::json j = {{"error", to_json(*error)},
                          {"position", to_json(p)},
                          {"position_force", to_json(f)},
                          {"peak_force_ratio", ratio}};
      if (!files.empty()) j["files"] = files;
      std::cout << j.dump(2) << '\n';
    } else {
      for (const auto& [name, r] : {std::pair{"position", &p}, std::pair{"position-force", &f}}) {
        std::cout << name << ": peak internal force " << r->closed.peak_force_n << " N (rms "
                  << r->closed.rms_force_n << "), peak torque " << r->closed.peak_torque_nm
                  << " N m, completed " << (r->completed ? "yes" : "no") << '\n';
      }
      std::cout << "position / position-force peak force: " << ratio << "x\n";
      for (const auto& file : files) std::cout << "wrote " << file << '\n';
    }
    return f.completed ? 0 : 3;
  });
}

}  // namespace

void add_sim_commands(CLI::App& app) {
  add_bench_closed_chain(app);
  add_sim_turn(app);
  add_sim_render(app);
  add_bench_sim(app);
}

}  // namespace bimanip::app
