#include "bimanip/task/planner_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bimanip/robot/cell_loader.hpp"

namespace bimanip::task {
namespace {

std::vector<Eigen::Vector3d> parse_offsets(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0)
    throw std::invalid_argument("planner.cube_positions: expected a non-empty list of [x, y, z]");
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = "planner.cube_positions[" + std::to_string(i) + "]";
    if (!node[i].IsSequence() || node[i].size() != 3)
      throw std::invalid_argument(key + ": expected [x, y, z] in metres");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      try {
        v[k] = node[i][static_cast<std::size_t>(k)].as<double>();
      } catch (const YAML::Exception&) {
        throw std::invalid_argument(key + ": expected numbers");
      }
      if (!std::isfinite(v[k])) throw std::invalid_argument(key + ": expected finite numbers");
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace

PlannerConfig parse_planner_config(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not YAML: " + e.what());
  }
  PlannerConfig config;
  const YAML::Node planner = root["planner"];
  if (!planner) return config;
  if (!planner.IsMap()) throw std::invalid_argument(source + ": planner: expected a map");
  try {
    for (const auto& entry : planner) {
      const auto key = entry.first.as<std::string>();
      if (key == "times") {
        config.times = load_motion_times(entry.second);
      } else if (key == "cube_positions") {
        config.cube_offsets = parse_offsets(entry.second);
      } else if (key == "start_orientation") {
        const int o = entry.second.as<int>();
        if (o < -1 || o >= 24)
          throw std::invalid_argument("planner.start_orientation: must be 0..23 or -1 (any)");
        config.start_orientation = o;
      } else {
        throw std::invalid_argument("planner." + key + ": unknown key");
      }
    }
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(source + ": planner.start_orientation: expected an integer");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return config;
}

PlannerConfig load_planner_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the planner configuration");
  std::stringstream text;
  text << in.rdbuf();
  return parse_planner_config(text.str(), path);
}

std::string default_planner_config_path() {
  if (const char* env = std::getenv("BIMANIP_PLANNER_CONFIG")) return env;
  return std::string(BIMANIP_SOURCE_DIR) + "/config/task.yaml";
}

PlannerSetup::PlannerSetup(robot::CellModel model, const PlannerConfig& config) {
  const double opening = model.cube_size_m * std::sqrt(2.0);
  for (const auto& arm : model.arms)
    if (opening < arm.gripper.min_width_m || opening > arm.gripper.max_width_m)
      throw std::invalid_argument(
          "infeasible cell: " + arm.name + "'s jaws open " +
          std::to_string(arm.gripper.min_width_m) + ".." + std::to_string(arm.gripper.max_width_m) +
          " m, a grasp across the cube's diagonal needs " + std::to_string(opening) + " m");
  CellLayout layout;
  layout.geometry = robot::GraspGeometry::from(model);
  layout.start_orientation = config.start_orientation;
  layout.cube_positions.clear();
  for (const auto& offset : config.cube_offsets)
    layout.cube_positions.push_back(model.T_world_cube_home.translation() + offset);
  // The home orientation of the cell's cube frame is folded into orientation 0 = identity: the
  // planner's placements are axis-aligned with the world.
  MotionTimeModel motion(model.arms, config.times);
  kinematics_ = std::make_unique<robot::CellKinematics>(std::move(model));
  oracle_ = std::make_unique<CellGraspOracle>(*kinematics_);
  cell_ = std::make_unique<PlanningCell>(*oracle_, std::move(motion), std::move(layout));
}

std::unique_ptr<PlannerSetup> PlannerSetup::load(const std::string& cell_path,
                                                 const std::string& planner_path) {
  auto model = robot::load_cell_model(cell_path.empty() ? robot::default_cell_path() : cell_path);
  const auto config =
      load_planner_config(planner_path.empty() ? default_planner_config_path() : planner_path);
  return std::make_unique<PlannerSetup>(std::move(model), config);
}

}  // namespace bimanip::task
