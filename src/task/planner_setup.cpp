#include "bimanip/task/planner_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bimanip/common/config_file.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/robot/cube_frames.hpp"
#include "bimanip/robot/pose.hpp"
#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {

Eigen::Vector3d parse_vector(const YAML::Node& node, const std::string& key, const char* unit) {
  if (!node.IsSequence() || node.size() != 3)
    throw std::invalid_argument(key + ": expected [x, y, z] in " + unit);
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    try {
      v[k] = node[static_cast<std::size_t>(k)].as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(key + ": expected numbers");
    }
    if (!std::isfinite(v[k])) throw std::invalid_argument(key + ": expected finite numbers");
  }
  return v;
}

// One site: [x, y, z] (an axis-aligned hand-over station; turns only at the first), or
// {offset: [x, y, z], rpy_deg: [r, p, y], turns: bool, supported: bool}. The first (home, on
// its post) is supported unless it says otherwise.
bool parse_bool(const YAML::Node& node, const std::string& key) {
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(key + ": expected true or false");
  }
}

CubeSite parse_site(const YAML::Node& node, std::size_t i) {
  const std::string key = "planner.cube_positions[" + std::to_string(i) + "]";
  CubeSite site;
  site.turns = i == 0;
  site.supported = i == 0;
  if (!node.IsMap()) {
    site.position = parse_vector(node, key, "metres");
    return site;
  }
  for (const auto& entry : node) {
    const auto name = entry.first.as<std::string>();
    if (name == "offset") {
      site.position = parse_vector(entry.second, key + ".offset", "metres");
    } else if (name == "rpy_deg") {
      const Eigen::Vector3d rpy = parse_vector(entry.second, key + ".rpy_deg", "degrees");
      site.rotation =
          robot::pose_from_xyz_rpy(Eigen::Vector3d::Zero(), rpy * M_PI / 180.0).linear();
    } else if (name == "turns") {
      site.turns = parse_bool(entry.second, key + ".turns");
    } else if (name == "supported") {
      site.supported = parse_bool(entry.second, key + ".supported");
    } else {
      std::string what = key + ".";
      what += name;
      what += ": unknown key (offset, rpy_deg, turns, supported)";
      throw std::invalid_argument(what);
    }
  }
  if (i == 0 && !site.rotation.isIdentity(1e-12))
    throw std::invalid_argument(key + ": the first site is the cube's home, it cannot be rotated");
  return site;
}

std::vector<CubeSite> parse_sites(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0)
    throw std::invalid_argument("planner.cube_positions: expected a non-empty list of sites");
  std::vector<CubeSite> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(parse_site(node[i], i));
  return out;
}

}  // namespace

Eigen::Isometry3d SnappedStart::T_world_cube() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               orientation_matrix(orientation);
  T.translation() = position;
  return T;
}

SnappedStart snap_start_pose(const Eigen::Isometry3d& T_world_cube) {
  SnappedStart s;
  const Eigen::Matrix3d R = T_world_cube.linear();
  s.orientation = robot::nearest_orientation(R);
  s.position = T_world_cube.translation();
  const Eigen::Matrix3d residual = R * orientation_matrix(s.orientation).transpose();  // in world
  s.yaw_rad = std::atan2(residual(1, 0), residual(0, 0));
  s.residual_rad = Eigen::AngleAxisd(residual).angle();
  return s;
}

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
  std::string key;  // the one being read, for YAML type errors
  try {
    for (const auto& entry : planner) {
      key = entry.first.as<std::string>();
      if (key == "times") {
        config.times = load_motion_times(entry.second);
      } else if (key == "execution_times") {
        config.execution = load_execution_times(entry.second);
      } else if (key == "cube_positions") {
        config.cube_sites = parse_sites(entry.second);
      } else if (key == "start_orientation") {
        const auto o = entry.second.as<int>();
        if (o < -1 || o >= 24)
          throw std::invalid_argument("planner.start_orientation: must be 0..23 or -1 (any)");
        config.start_orientation = o;
      } else if (key == "pre_grasp_offset") {
        const auto d = entry.second.as<double>();
        if (!(d >= 0.0 && d < 0.5))
          throw std::invalid_argument("planner.pre_grasp_offset: must be 0..0.5 m");
        config.pre_grasp_offset_m = d;
      } else {
        throw std::invalid_argument("planner." + key + ": unknown key");
      }
    }
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(source + ": planner." + key + ": expected a number");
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
  return common::default_config_file("BIMANIP_PLANNER_CONFIG", "task.yaml");
}

PlannerSetup::PlannerSetup(robot::CellModel model, const PlannerConfig& config) {
  const double opening = model.cube_size_m * std::sqrt(2.0);
  for (const auto& arm : model.arms)
    if (opening < arm.gripper.min_width_m || opening > arm.gripper.max_width_m)
      throw std::invalid_argument(
          "infeasible cell: " + arm.name + "'s jaws open " +
          std::to_string(arm.gripper.min_width_m) + ".." + std::to_string(arm.gripper.max_width_m) +
          " m, a grasp across the cube's diagonal needs " + std::to_string(opening) + " m");
  CellLayout layout{.geometry = robot::GraspGeometry(model)};
  layout.start_orientation = config.start_orientation;
  layout.pre_grasp_offset_m = config.pre_grasp_offset_m;
  layout.cube_sites = config.cube_sites;
  for (auto& site : layout.cube_sites) site.position += model.T_world_cube_home.translation();
  if (config.start_T_world_cube) {
    const SnappedStart start = snap_start_pose(*config.start_T_world_cube);
    layout.start_orientation = start.orientation;
    layout.cube_sites.front().position = start.position;
    layout.cube_sites.front().rotation =
        Eigen::AngleAxisd(start.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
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
