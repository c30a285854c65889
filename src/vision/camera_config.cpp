#include "bimanip/vision/camera_config.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bimanip::vision {
namespace {

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::invalid_argument(source + ": key '" + key + "' " + why);
  }
  [[nodiscard]] YAML::Node child(const YAML::Node& parent, const std::string& path,
                                 const std::string& name) const {
    const std::string key = path.empty() ? name : path + "." + name;
    if (!parent.IsMap() || !parent[name]) fail(key, "is missing");
    return parent[name];
  }
  [[nodiscard]] double number(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a number");
    }
  }
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& n, const std::string& key,
                                            std::size_t count) const {
    if (!n.IsSequence() || n.size() != count)
      fail(key, "must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i)
      v.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }
};

}  // namespace

effector::CameraInfo parse_camera_info(std::string_view yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
  const Reader r{source};
  effector::CameraInfo info;
  if (root.IsMap() && root["name"]) info.name = root["name"].as<std::string>();
  const YAML::Node k = r.child(root, "", "intrinsics");
  for (const char* key : {"width", "height"}) {
    const double v = r.number(r.child(k, "intrinsics", key), std::string("intrinsics.") + key);
    if (!(v >= 1 && v <= 100000) || v != static_cast<int>(v))
      r.fail(std::string("intrinsics.") + key, "must be a positive whole number of pixels");
    (std::string(key) == "width" ? info.intrinsics.width : info.intrinsics.height) =
        static_cast<int>(v);
  }
  info.intrinsics.fx = r.number(r.child(k, "intrinsics", "fx"), "intrinsics.fx");
  info.intrinsics.fy = r.number(r.child(k, "intrinsics", "fy"), "intrinsics.fy");
  info.intrinsics.cx = r.number(r.child(k, "intrinsics", "cx"), "intrinsics.cx");
  info.intrinsics.cy = r.number(r.child(k, "intrinsics", "cy"), "intrinsics.cy");
  if (!(info.intrinsics.fx > 0)) r.fail("intrinsics.fx", "must be positive");
  if (!(info.intrinsics.fy > 0)) r.fail("intrinsics.fy", "must be positive");
  const YAML::Node T = r.child(root, "", "T_world_camera");
  const auto t =
      r.numbers(r.child(T, "T_world_camera", "translation"), "T_world_camera.translation", 3);
  const auto q =
      r.numbers(r.child(T, "T_world_camera", "quaternion"), "T_world_camera.quaternion", 4);
  Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (!(quat.norm() > 1e-6)) r.fail("T_world_camera.quaternion", "must not be zero (w, x, y, z)");
  info.T_world_camera = Eigen::Isometry3d::Identity();
  info.T_world_camera.linear() = quat.normalized().toRotationMatrix();
  info.T_world_camera.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return info;
}

effector::CameraInfo load_camera_info(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read camera file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_camera_info(ss.str(), path);
}

}  // namespace bimanip::vision
