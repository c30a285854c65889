// YAML to SimConfig. Every key is checked against the ones this file reads, so a typo in a
// fault name is an error rather than a silently fault-free run.
#include "bimanip/sim/sim_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "bimanip/robot/pose.hpp"

namespace bimanip::sim {
namespace {

class Reader {
 public:
  Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::invalid_argument(source_ + ": " + key + ": " + why);
  }

  void expect_keys(const YAML::Node& node, const std::string& path,
                   std::initializer_list<const char*> keys) const {
    if (!node) return;
    if (!node.IsMap()) fail(path.empty() ? "(top level)" : path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      bool known = false;
      for (const char* allowed : keys) known = known || k == allowed;
      if (!known) fail(join(path, k), "unknown key");
    }
  }

  void number(const YAML::Node& node, const std::string& path, double& out, double lo,
              double hi) const {
    if (!node) return;
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "expected a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << "value " << v << " is outside [" << lo << ", " << hi << "]";
      fail(path, os.str());
    }
    out = v;
  }

  void vector3(const YAML::Node& node, const std::string& path, Eigen::Vector3d& out,
               double bound) const {
    if (!node) return;
    if (!node.IsSequence() || node.size() != 3) fail(path, "expected a list of 3 numbers");
    for (int i = 0; i < 3; ++i)
      number(node[i], path + "[" + std::to_string(i) + "]", out[i], -bound, bound);
  }

  void flag(const YAML::Node& node, const std::string& key, bool& out) const {
    if (!node) return;
    try {
      out = node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string source_;
};

void read_cube(const Reader& r, const YAML::Node& n, CubeConfig& c) {
  r.expect_keys(n, "cube",
                {"breakaway_torque_nm", "detent_torque_nm", "friction_torque_nm", "jam_probability",
                 "jammed_turns", "jam_breakaway_factor", "mass_kg", "size_error_m", "on_pedestal",
                 "on_table", "position_m", "rpy_rad"});
  if (!n) return;
  r.number(n["breakaway_torque_nm"], "cube.breakaway_torque_nm", c.breakaway_torque_nm, 1e-4, 100);
  r.number(n["detent_torque_nm"], "cube.detent_torque_nm", c.detent_torque_nm, 0, 100);
  r.number(n["friction_torque_nm"], "cube.friction_torque_nm", c.friction_torque_nm, 0, 100);
  r.number(n["jam_probability"], "cube.jam_probability", c.jam_probability, 0, 1);
  if (n["jammed_turns"]) {
    double v = c.jammed_turns;
    r.number(n["jammed_turns"], "cube.jammed_turns", v, 0, 1000);
    if (v != std::floor(v)) r.fail("cube.jammed_turns", "expected a whole number");
    c.jammed_turns = static_cast<int>(v);
  }
  r.number(n["jam_breakaway_factor"], "cube.jam_breakaway_factor", c.jam_breakaway_factor, 1, 1e3);
  r.number(n["mass_kg"], "cube.mass_kg", c.mass_kg, 1e-3, 10);
  r.number(n["size_error_m"], "cube.size_error_m", c.size_error_m, -0.005, 0.005);
  r.flag(n["on_pedestal"], "cube.on_pedestal", c.on_pedestal);
  r.flag(n["on_table"], "cube.on_table", c.on_table);
  if (n["position_m"] || n["rpy_rad"]) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    r.vector3(n["position_m"], "cube.position_m", p, 100);
    r.vector3(n["rpy_rad"], "cube.rpy_rad", rpy, 10);
    c.T_world_cube = robot::pose_from_xyz_rpy(p, rpy);
  }
}

// obstacles: a list of {position_m: [x, y, z], size_m: [sx, sy, sz], rpy_rad: [r, p, y]} (rpy
// optional), named obstacle0, obstacle1, ...
// table: {position_m: [x, y, z], size_m: [sx, sy, sz]}, its centre and edges, axis-aligned.
void read_table(const Reader& r, const YAML::Node& n, std::optional<ObstacleBox>& out) {
  if (!n) return;
  r.expect_keys(n, "table", {"position_m", "size_m"});
  if (!n["position_m"] || !n["size_m"]) r.fail("table", "needs position_m and size_m");
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Zero();
  r.vector3(n["position_m"], "table.position_m", p, 100);
  r.vector3(n["size_m"], "table.size_m", size, 100);
  for (int k = 0; k < 3; ++k)
    if (!(size[k] >= 0.001)) r.fail("table.size_m", "every edge must be at least 1 mm");
  out = ObstacleBox{"table", Eigen::Isometry3d(Eigen::Translation3d(p)), 0.5 * size};
}

void read_obstacles(const Reader& r, const YAML::Node& n, std::vector<ObstacleBox>& out) {
  if (!n) return;
  if (!n.IsSequence()) r.fail("obstacles", "expected a list of boxes");
  out.clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    r.expect_keys(n[i], path, {"position_m", "size_m", "rpy_rad"});
    if (!n[i]["position_m"] || !n[i]["size_m"]) r.fail(path, "a box needs position_m and size_m");
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Zero(),
                    rpy = Eigen::Vector3d::Zero();
    r.vector3(n[i]["position_m"], path + ".position_m", p, 100);
    r.vector3(n[i]["size_m"], path + ".size_m", size, 100);
    r.vector3(n[i]["rpy_rad"], path + ".rpy_rad", rpy, 10);
    for (int k = 0; k < 3; ++k)
      if (!(size[k] >= 0.001)) r.fail(path + ".size_m", "every edge must be at least 1 mm");
    out.push_back({"obstacle" + std::to_string(i), robot::pose_from_xyz_rpy(p, rpy), 0.5 * size});
  }
}

void read_servo(const Reader& r, const YAML::Node& n, ServoConfig& c) {
  r.expect_keys(n, "servo", {"gripper_kp", "gripper_kd"});
  if (!n) return;
  r.number(n["gripper_kp"], "servo.gripper_kp", c.gripper_kp, 1, 1e7);
  r.number(n["gripper_kd"], "servo.gripper_kd", c.gripper_kd, 0, 1e5);
}

effector::Arm read_arm(const Reader& r, const YAML::Node& n, const std::string& path,
                       effector::Arm fallback) {
  if (!n) return fallback;
  const std::string arm = n.as<std::string>();
  if (arm == "arm1") return effector::Arm::A1;
  if (arm == "arm2") return effector::Arm::A2;
  r.fail(path, "expected arm1 or arm2, got '" + arm + "'");
}

// A pose error of one arm's part (its base, its eye camera): which arm, how far, how turned.
template <class PoseError>
void read_pose_error(const Reader& r, const YAML::Node& n, const std::string& path,
                     double max_position_m, double max_rpy_rad, PoseError& e) {
  r.expect_keys(n, path, {"arm", "position_m", "rpy_rad"});
  if (!n) return;
  e.arm = read_arm(r, n["arm"], path + ".arm", e.arm);
  r.vector3(n["position_m"], path + ".position_m", e.position_m, max_position_m);
  r.vector3(n["rpy_rad"], path + ".rpy_rad", e.rpy_rad, max_rpy_rad);
}

void read_faults(const Reader& r, const YAML::Node& n, Faults& f) {
  r.expect_keys(n, "faults", {"base_error", "hand_eye", "ft", "camera", "gripper"});
  if (!n) return;
  read_pose_error(r, n["base_error"], "faults.base_error", 0.5, 0.5, f.base_error);
  read_pose_error(r, n["hand_eye"], "faults.hand_eye", 0.05, 0.2, f.hand_eye);
  const YAML::Node ft = n["ft"];
  r.expect_keys(ft, "faults.ft",
                {"force_noise_n", "torque_noise_nm", "force_bias_n", "torque_bias_nm"});
  if (ft) {
    r.number(ft["force_noise_n"], "faults.ft.force_noise_n", f.ft.force_noise_n, 0, 1e3);
    r.number(ft["torque_noise_nm"], "faults.ft.torque_noise_nm", f.ft.torque_noise_nm, 0, 1e2);
    r.vector3(ft["force_bias_n"], "faults.ft.force_bias_n", f.ft.force_bias_n, 1e3);
    r.vector3(ft["torque_bias_nm"], "faults.ft.torque_bias_nm", f.ft.torque_bias_nm, 1e2);
  }
  const YAML::Node cam = n["camera"];
  r.expect_keys(cam, "faults.camera", {"noise_std", "light_scale"});
  if (cam) {
    r.number(cam["noise_std"], "faults.camera.noise_std", f.camera.noise_std, 0, 128);
    r.number(cam["light_scale"], "faults.camera.light_scale", f.camera.light_scale, 0, 10);
  }
  const YAML::Node g = n["gripper"];
  r.expect_keys(g, "faults.gripper", {"friction_scale"});
  if (g)
    r.number(g["friction_scale"], "faults.gripper.friction_scale", f.gripper.friction_scale, 0, 10);
}

}  // namespace

SimConfig parse_sim_config(const std::string& yaml_text, const std::string& source,
                           const SimConfig& base) {
  const Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
  SimConfig c = base;
  if (root.IsNull()) return c;
  r.expect_keys(root, "",
                {"seed", "servo_period_s", "image_width", "image_height", "camera_fovy_rad",
                 "gripper_mass_kg", "jaw_mass_kg", "pad_friction", "servo", "cube", "faults",
                 "obstacles", "table"});
  double seed = static_cast<double>(c.seed);
  r.number(root["seed"], "seed", seed, 0, 9.0e15);
  c.seed = static_cast<std::uint64_t>(seed);
  r.number(root["servo_period_s"], "servo_period_s", c.servo_period_s, 1e-4, 0.01);
  double w = c.image_width, h = c.image_height;
  r.number(root["image_width"], "image_width", w, 16, 4096);
  r.number(root["image_height"], "image_height", h, 16, 4096);
  c.image_width = static_cast<int>(w);
  c.image_height = static_cast<int>(h);
  r.number(root["camera_fovy_rad"], "camera_fovy_rad", c.camera_fovy_rad, 0.05, 3.0);
  r.number(root["gripper_mass_kg"], "gripper_mass_kg", c.gripper_mass_kg, 0.01, 100);
  r.number(root["jaw_mass_kg"], "jaw_mass_kg", c.jaw_mass_kg, 0.001, 10);
  r.number(root["pad_friction"], "pad_friction", c.pad_friction, 0.01, 10);
  read_servo(r, root["servo"], c.servo);
  read_cube(r, root["cube"], c.cube);
  read_faults(r, root["faults"], c.faults);
  read_obstacles(r, root["obstacles"], c.obstacles);
  read_table(r, root["table"], c.table);
  if (c.cube.on_table) {
    if (!c.table) c.table = default_table();
    if (!c.cube.T_world_cube)
      r.fail("cube.on_table", "needs the cube's pose on it (cube.position_m and cube.rpy_rad)");
  }
  return c;
}

ObstacleBox default_table() {
  return {"table", Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.73)),
          Eigen::Vector3d(0.65, 0.2, 0.02)};
}

double resting_height(const ObstacleBox& table, double cube_size_m) {
  return table.T_world_box.translation().z() + table.half_extents_m.z() + 0.5 * cube_size_m;
}

void check_rests_on_table(const Eigen::Isometry3d& T_world_cube, const ObstacleBox& table,
                          double cube_size_m, const std::string& key) {
  const Eigen::Vector3d p = T_world_cube.translation();
  const double z = resting_height(table, cube_size_m);
  if (std::abs(p.z() - z) > 0.001)
    throw std::invalid_argument(fmt::format(
        "{}: the cube's centre is at z {:.4f} m; resting on the table it is at {:.4f} m", key,
        p.z(), z));
  const Eigen::Vector3d local = table.T_world_box.inverse() * p;
  const Eigen::Vector3d& h = table.half_extents_m;
  if (std::abs(local.x()) > h.x() || std::abs(local.y()) > h.y())
    throw std::invalid_argument(fmt::format(
        "{}: the cube at ({:.3f}, {:.3f}) m is off the table ({:.3f}..{:.3f} x {:.3f}..{:.3f} m)",
        key, p.x(), p.y(), table.T_world_box.translation().x() - h.x(),
        table.T_world_box.translation().x() + h.x(), table.T_world_box.translation().y() - h.y(),
        table.T_world_box.translation().y() + h.y()));
  double best = 1.0;  // |cos| of the most vertical cube axis
  for (int k = 0; k < 3; ++k)
    best = std::min(best, 1.0 - std::abs(T_world_cube.linear().col(k).z()));
  if (std::acos(1.0 - best) > M_PI / 180.0)
    throw std::invalid_argument(fmt::format(
        "{}: the cube does not rest on a face: its most vertical axis is {:.1f} deg from vertical",
        key, std::acos(1.0 - best) * 180.0 / M_PI));
}

SimConfig load_sim_config(const std::string& path, const SimConfig& base) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("sim config: cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sim_config(ss.str(), path, base);
}

}  // namespace bimanip::sim
