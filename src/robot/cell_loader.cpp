#include "bimanip/robot/cell_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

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
  double angle = 1.0;  // radians per unit of the file
};

Eigen::Isometry3d pose(const At& at, const Units& units) {
  const Eigen::Vector3d xyz = at["xyz"].vec3();
  const Eigen::Vector3d rpy = at["rpy"].vec3() * units.angle;
  // URDF convention: fixed-axis roll (x), then pitch (y), then yaw (z).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = xyz;
  return T;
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

void joint(const At& at, const Units& u, JointModel& j, LinkInertia& link) {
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
}

void gripper(const At& at, GripperModel& g) {
  g.min_width_m = at["min_width"].positive();
  g.max_width_m = at["max_width"].positive();
  if (g.max_width_m <= g.min_width_m) at["max_width"].fail("must be greater than min_width");
  g.max_force_n = at["max_force"].positive();
  g.jaw_depth_m = at["jaw_depth"].positive();
}

ArmModel arm(const At& at, const Units& u) {
  ArmModel a;
  a.name = at["name"].text();
  const At joints = at["joints"];
  if (joints.size() != 6) joints.fail("expected 6 joints, got " + std::to_string(joints.size()));
  a.joints.resize(joints.size());
  a.links.resize(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) joint(joints[i], u, a.joints[i], a.links[i]);
  const At flange = at["flange"];
  a.T_flange_sensor = pose(flange["sensor"], u);
  a.T_flange_tool = pose(flange["tool"], u);
  a.T_flange_camera = pose(flange["camera"], u);
  gripper(at["gripper"], a.gripper);
  return a;
}

CellModel cell(const At& root) {
  if (!root.node.IsMap()) root.fail("expected a mapping at the top level");
  const Units u = units(root);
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
  if (c.cube_size_m > c.arms[0].gripper.max_width_m)
    cube["size"].fail("the cube is wider than the gripper opens");
  return c;
}

}  // namespace

namespace {
CellModel cell_or_error(const YAML::Node& root, const std::string& source) {
  try {
    return cell(At{root, ""});
  } catch (const CellConfigError& e) {
    throw CellConfigError(source + ": " + e.what());
  }
}
}  // namespace

CellModel parse_cell_model(const std::string& yaml_text, const std::string& source) {
  try {
    return cell_or_error(YAML::Load(yaml_text), source);
  } catch (const YAML::Exception& e) {
    throw CellConfigError(source + ": not valid YAML: " + e.what());
  }
}

CellModel load_cell_model(const std::string& path) {
  try {
    return cell_or_error(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw CellConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw CellConfigError(path + ": not valid YAML: " + e.what());
  }
}

std::string default_cell_path() {
  // Installed or moved binaries can point elsewhere with BIMANIP_CELL.
  if (const char* env = std::getenv("BIMANIP_CELL")) return env;
  return std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml";
}

}  // namespace bimanip::robot
