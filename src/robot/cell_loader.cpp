#include "bimanip/robot/cell_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "bimanip/common/config_file.hpp"
#include "bimanip/robot/pose.hpp"
#include "bimanip/robot/urdf_chain.hpp"

namespace bimanip::robot {
namespace {

// A YAML node with the key path that led to it, so every error can say where it is.
struct At {
  YAML::Node node;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const {
    throw CellConfigError(path.empty() ? what : path + ": " + what);
  }
  At operator[](const std::string& key) const {
    if (!node.IsMap()) fail("expected a mapping");
    const YAML::Node child = node[key];
    const std::string child_path = path.empty() ? key : path + "." + key;
    if (!child.IsDefined() || child.IsNull()) throw CellConfigError(child_path + ": missing");
    return {child, child_path};
  }
  [[nodiscard]] bool has(const std::string& key) const {
    return node.IsMap() && node[key].IsDefined() && !node[key].IsNull();
  }
  [[nodiscard]] std::size_t size() const {
    if (!node.IsSequence()) fail("expected a list");
    return node.size();
  }
  At operator[](std::size_t i) const {
    (void)size();
    return {node[i], path + "[" + std::to_string(i) + "]"};
  }
  [[nodiscard]] double number() const {
    if (!node.IsScalar()) fail("expected a number");
    try {
      const double v = node.as<double>();
      if (!std::isfinite(v)) fail("expected a finite number");
      return v;
    } catch (const YAML::BadConversion&) {
      fail("expected a number, got '" + node.Scalar() + "'");
    }
  }
  [[nodiscard]] double positive() const {
    const double v = number();
    if (v <= 0.0) fail("expected a positive number, got " + node.Scalar());
    return v;
  }
  [[nodiscard]] std::string text() const {
    if (!node.IsScalar()) fail("expected a string");
    return node.Scalar();
  }
  [[nodiscard]] Eigen::Vector3d vec3() const {
    if (!node.IsSequence() || node.size() != 3) fail("expected a list of 3 numbers");
    return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
  }
};

struct Units {
  double angle = 1.0;     // radians per unit of the file
  std::string directory;  // of the file, for relative URDF paths
};

Eigen::Isometry3d pose(const At& at, const Units& units) {
  const Eigen::Vector3d xyz = at["xyz"].vec3();
  const Eigen::Vector3d rpy = at["rpy"].vec3() * units.angle;
  return pose_from_xyz_rpy(xyz, rpy);
}

Units units(const At& root) {
  Units u;
  if (!root.has("units")) return u;
  const At at = root["units"];
  if (at.has("length") && at["length"].text() != "m")
    at["length"].fail("lengths must be in metres ('m'), got '" + at["length"].text() + "'");
  if (at.has("angle")) {
    const std::string a = at["angle"].text();
    if (a == "deg") {
      u.angle = std::numbers::pi / 180.0;
    } else if (a != "rad") {
      at["angle"].fail("expected 'rad' or 'deg', got '" + a + "'");
    }
  }
  return u;
}

void joint(const At& at, const Units& u, JointModel& j, LinkInertia& link, double& radius) {
  j.name = at["name"].text();
  j.T_parent_joint = pose(at["origin"], u);
  const At axis = at["axis"];
  const Eigen::Vector3d a = axis.vec3();
  if (a.norm() < 1e-9) axis.fail("axis must not be zero");
  j.axis = a.normalized();
  const At lim = at["limits"];
  j.lower_rad = lim["lower"].number() * u.angle;
  j.upper_rad = lim["upper"].number() * u.angle;
  if (j.lower_rad >= j.upper_rad) lim["upper"].fail("must be greater than limits.lower");
  j.max_velocity_radps = lim["velocity"].positive() * u.angle;
  j.max_acceleration_radps2 = lim["acceleration"].positive() * u.angle;
  j.max_effort_nm = lim["effort"].positive();
  const At l = at["link"];
  link.mass_kg = l["mass"].positive();
  link.com = l["com"].vec3();
  link.diagonal_inertia = l["inertia"].vec3();
  for (int k = 0; k < 3; ++k)
    if (link.diagonal_inertia[k] <= 0.0) l["inertia"][std::size_t(k)].fail("must be positive");
  radius = l["radius"].positive();
}

void gripper(const At& at, GripperModel& g) {
  g.min_width_m = at["min_width"].positive();
  g.max_width_m = at["max_width"].positive();
  if (g.max_width_m <= g.min_width_m) at["max_width"].fail("must be greater than min_width");
  g.max_force_n = at["max_force"].positive();
  g.jaw_depth_m = at["jaw_depth"].positive();
  if (at.has("groove_face")) g.groove_face_m = at["groove_face"].positive();
  if (at.has("mass")) g.mass_kg = at["mass"].positive();
  if (at.has("com")) g.com_sensor_m = at["com"].vec3();
}

// `urdf: {file, base_link, tip_link}` instead of `joints`: the chain comes from the URDF
// (relative paths from the YAML's folder), its tip link being the tool unless flange.tool says.
void urdf_joints(const At& at, const Units& u, ArmModel& a) {
  std::string file = at["file"].text();
  if (!file.empty() && file.front() != '/' && !u.directory.empty()) file = u.directory + "/" + file;
  ArmModel chain;
  try {
    chain = load_urdf_chain(file, at["base_link"].text(), at["tip_link"].text());
  } catch (const UrdfError& e) {
    at.fail(e.what());
  }
  if (chain.joints.size() != 6)
    at.fail("the URDF chain has " + std::to_string(chain.joints.size()) +
            " moving joints, expected 6");
  a.joints = std::move(chain.joints);
  a.links = std::move(chain.links);
  a.link_radius_m = std::move(chain.link_radius_m);
  a.T_flange_tool = chain.T_flange_tool;
}

ArmModel arm(const At& at, const Units& u) {
  ArmModel a;
  a.name = at["name"].text();
  const At flange = at["flange"];
  if (at.has("urdf")) {
    urdf_joints(at["urdf"], u, a);
    if (flange.has("tool")) a.T_flange_tool = pose(flange["tool"], u);
  } else {
    const At joints = at["joints"];
    if (joints.size() != 6) joints.fail("expected 6 joints, got " + std::to_string(joints.size()));
    a.joints.resize(joints.size());
    a.links.resize(joints.size());
    a.link_radius_m.resize(joints.size());
    for (std::size_t i = 0; i < joints.size(); ++i)
      joint(joints[i], u, a.joints[i], a.links[i], a.link_radius_m[i]);
    a.T_flange_tool = pose(flange["tool"], u);
  }
  a.T_flange_sensor = pose(flange["sensor"], u);
  a.T_flange_camera = pose(flange["camera"], u);
  gripper(at["gripper"], a.gripper);
  return a;
}

CellModel cell(const At& root, const std::string& directory) {
  if (!root.node.IsMap()) root.fail("expected a mapping at the top level");
  Units u = units(root);
  u.directory = directory;
  CellModel c;
  const At cube = root["cube"];
  c.cube_size_m = cube["size"].positive();
  c.T_world_cube_home = pose(cube["home"], u);
  const At arms = root["arms"];
  if (arms.size() != 2) arms.fail("expected 2 arms, got " + std::to_string(arms.size()));
  for (std::size_t i = 0; i < 2; ++i) {
    c.arms[i] = arm(arms[i], u);
    c.T_world_base[i] = pose(arms[i]["base"], u);
  }
  if (c.arms[0].name == c.arms[1].name) arms[1]["name"].fail("duplicate arm name");
  // The jaws hold the cube by two opposite edges, across a face diagonal.
  const GripperModel& g = c.arms[0].gripper;
  const double diagonal = c.cube_size_m * std::sqrt(2.0);
  if (diagonal > g.max_width_m || diagonal < g.min_width_m)
    cube["size"].fail("the cube's face diagonal (" + std::to_string(diagonal) +
                      " m) is outside the jaws' opening range");
  return c;
}

}  // namespace

namespace {
CellModel cell_or_error(const YAML::Node& root, const std::string& source,
                        const std::string& directory) {
  try {
    return cell(At{root, ""}, directory);
  } catch (const CellConfigError& e) {
    throw CellConfigError(source + ": " + e.what());
  }
}
}  // namespace

CellModel parse_cell_model(const std::string& yaml_text, const std::string& source) {
  try {
    return cell_or_error(YAML::Load(yaml_text), source, "");
  } catch (const YAML::Exception& e) {
    throw CellConfigError(source + ": not valid YAML: " + e.what());
  }
}

CellModel load_cell_model(const std::string& path) {
  try {
    return cell_or_error(YAML::LoadFile(path), path,
                         std::filesystem::path(path).parent_path().string());
  } catch (const YAML::BadFile&) {
    throw CellConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw CellConfigError(path + ": not valid YAML: " + e.what());
  }
}

std::string default_cell_path() { return common::default_config_file("BIMANIP_CELL", "cell.yaml"); }

}  // namespace bimanip::robot
