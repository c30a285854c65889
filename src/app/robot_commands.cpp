// Robot sub-commands: `cell` (the cell model and which grasp pairs can turn each face at a cube
// pose) and `bench kinematics` (IK against Orocos KDL, grasp feasibility timing).

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/commands.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/robot/grasp_feasibility.hpp"
#include "bimanip/robot/pose.hpp"
#include "kinematics_benchmark.hpp"

namespace bimanip::app {
namespace {

using nlohmann::json;
using namespace bimanip::robot;

// "x y z roll pitch yaw" in metres and radians.
Eigen::Isometry3d parse_pose(const std::string& text) {
  std::istringstream in(text);
  std::array<double, 6> v{};
  for (std::size_t i = 0; i < 6; ++i)
    if (!(in >> v[i]))
      throw std::invalid_argument(
          "--cube-pose: expected 6 numbers \"x y z roll pitch yaw\" (m, rad), got '" + text + "'");
  std::string rest;
  if (in >> rest) throw std::invalid_argument("--cube-pose: more than 6 numbers in '" + text + "'");
  return pose_from_xyz_rpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
}

json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d rpy = rpy_of(T.linear());
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}};
}

json arm_json(const CellKinematics& cell, int i) {
  const ArmKinematics& k = cell.arm(i);
  const ArmModel& m = k.model();
  json joints = json::array();
  for (const JointModel& j : m.joints)
    joints.push_back({{"name", j.name},
                      {"lower_rad", j.lower_rad},
                      {"upper_rad", j.upper_rad},
                      {"max_velocity_radps", j.max_velocity_radps},
                      {"max_acceleration_radps2", j.max_acceleration_radps2},
                      {"max_effort_nm", j.max_effort_nm}});
  return {{"name", m.name},
          {"T_world_base", pose_json(cell.T_world_base(i))},
          {"T_flange_tool", pose_json(m.T_flange_tool)},
          {"T_flange_sensor", pose_json(m.T_flange_sensor)},
          {"T_flange_camera", pose_json(m.T_flange_camera)},
          {"closed_form_ik", k.has_closed_form()},
          {"joints", joints},
          {"gripper",
           {{"min_width_m", m.gripper.min_width_m},
            {"max_width_m", m.gripper.max_width_m},
            {"max_force_n", m.gripper.max_force_n},
            {"jaw_depth_m", m.gripper.jaw_depth_m}}}};
}

json faces_json(const CellKinematics& cell, const std::array<FaceTurnFeasibility, 6>& faces) {
  json out = json::object();
  for (const FaceTurnFeasibility& f : faces) {
    json pairs = json::array();
    for (const FeasibleTurnPair& p : f.feasible) {
      const int turner = 1 - p.pair.holder_arm;
      pairs.push_back(
          {{"holder_arm", cell.arm(p.pair.holder_arm).model().name},
           {"holder", grasp_name(p.pair.holder.id)},
           {"turner_arm", cell.arm(turner).model().name},
           {"turner", grasp_name(p.pair.turner.id)},
           {"quarter_turns", p.quarter_turns},
           {"clearance_m", p.clearance_m},
           {"q_holder", std::vector<double>(p.q[std::size_t(p.pair.holder_arm)].data(),
                                            p.q[std::size_t(p.pair.holder_arm)].data() + 6)},
           {"q_turner", std::vector<double>(p.q[std::size_t(turner)].data(),
                                            p.q[std::size_t(turner)].data() + 6)}});
    }
    json reasons = json::object();
    for (std::size_t r = 1; r < f.failures_by_reason.size(); ++r)
      if (f.failures_by_reason[r] > 0)
        reasons[to_string(GraspCheck::Reason(r))] = f.failures_by_reason[r];
    json face = {{"feasible_pairs", pairs.size()},
                 {"pairs_checked", f.pairs_checked},
                 {"pairs", pairs},
                 {"infeasible_by_reason", reasons}};
    if (!f.example_failure.empty()) face["example_failure"] = f.example_failure;
    out[std::string(1, cube::face_letter(f.face))] = face;
  }
  return out;
}

std::string faces_text(const CellKinematics& cell,
                       const std::array<FaceTurnFeasibility, 6>& faces) {
  std::ostringstream s;
  for (const FaceTurnFeasibility& f : faces) {
    s << "  " << cube::face_letter(f.face) << ": " << f.feasible.size() << "/" << f.pairs_checked
      << " grasp pairs can turn it";
    if (f.feasible.empty()) {
      s << " (" << f.example_failure << ")\n";
      continue;
    }
    s << '\n';
    for (const FeasibleTurnPair& p : f.feasible) {
      s << "    holder " << cell.arm(p.pair.holder_arm).model().name << " "
        << grasp_name(p.pair.holder.id) << ", turner "
        << cell.arm(1 - p.pair.holder_arm).model().name << " " << grasp_name(p.pair.turner.id)
        << ", quarter turns";
      for (int t : p.quarter_turns) s << ' ' << t;
      s << '\n';
    }
  }
  return s.str();
}

void add_cell(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "cell", "Print the two-arm cell and which grasp pairs can turn each face at a cube pose");
  auto config = std::make_shared<std::string>(default_cell_path());
  auto cube_pose = std::make_shared<std::string>();
  auto json_out = std::make_shared<bool>(false);
  sub->add_option("--config", *config, "Cell YAML (default config/cell.yaml)");
  sub->add_option("--cube-pose", *cube_pose,
                  "Cube pose \"x y z roll pitch yaw\" in the world (m, rad); default: the "
                  "handling pose of the config");
  sub->add_flag("--json", *json_out, "Print one JSON object");
  on_run(sub, [config, cube_pose, json_out] {
    const CellKinematics cell(load_cell_model(*config));
    const Eigen::Isometry3d T_world_cube =
        cube_pose->empty() ? cell.model().T_world_cube_home : parse_pose(*cube_pose);
    const GraspFeasibility feasibility(cell);
    const auto faces =
        face_turn_feasibility(feasibility, GraspGeometry(cell.model()), T_world_cube);
    if (*json_out) {
      const json out = {
          {"config", *config},
          {"cube",
           {{"size_m", cell.model().cube_size_m}, {"T_world_cube", pose_json(T_world_cube)}}},
          {"arms", {arm_json(cell, 0), arm_json(cell, 1)}},
          {"faces", faces_json(cell, faces)}};
      std::cout << out.dump(2) << '\n';
      return 0;
    }
    std::cout << "cell " << *config << "\n";
    for (int i = 0; i < 2; ++i) {
      const ArmModel& m = cell.arm(i).model();
      const Eigen::Vector3d p = cell.T_world_base(i).translation();
      std::cout << "  " << m.name << ": base at (" << p.x() << ", " << p.y() << ", " << p.z()
                << "), " << m.joints.size() << " joints, closed-form IK "
                << (cell.arm(i).has_closed_form()
                        ? "yes"
                        : "no (" + cell.arm(i).closed_form_unavailable_reason() + ")")
                << "\n";
    }
    const Eigen::Vector3d c = T_world_cube.translation();
    std::cout << "cube " << cell.model().cube_size_m << " m at (" << c.x() << ", " << c.y() << ", "
              << c.z() << "); face turns (holder f2 + turner f1):\n"
              << faces_text(cell, faces);
    return 0;
  });
}

void add_bench_kinematics(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "kinematics", "IK (closed form, numeric) vs Orocos KDL NR_JL/LMA; grasp feasibility");
  auto options = std::make_shared<bench::KinematicsBenchOptions>();
  auto config = std::make_shared<std::string>(default_cell_path());
  auto json_out = std::make_shared<bool>(false);
  sub->add_option("--poses", options->poses, "Random reachable poses (default 10000)")
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--seed", options->seed, "Seed of the random joint vectors");
  sub->add_option("--guess-noise", options->guess_noise_rad,
                  "The iterative solvers start this far (rad, per joint) from the answer")
      ->check(CLI::Range(0.0, 3.2));
  sub->add_option("--feasibility-checks", options->feasibility_checks,
                  "Random grasp-feasibility checks timed")
      ->check(CLI::Range(0, 10000000));
  sub->add_option("--config", *config, "Cell YAML (default config/cell.yaml)");
  sub->add_flag("--json", *json_out, "Print one JSON object");
  on_run(sub, [options, config, json_out] {
    const auto r = bench::run_kinematics_bench(load_cell_model(*config), *options);
    std::cout << (*json_out ? bench::to_json(r).dump(2) + "\n" : bench::to_text(r));
    return 0;
  });
}

}  // namespace

void add_robot_commands(CLI::App& app) {
  add_cell(app);
  add_bench_kinematics(app);
}

}  // namespace bimanip::app
