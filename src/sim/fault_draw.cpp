#include "bimanip/sim/fault_draw.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "bimanip/robot/pose.hpp"
#include "bimanip/sim/sim_config.hpp"

namespace bimanip::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

constexpr std::array<FaultClass, 9> kClasses{
    FaultClass::None,        FaultClass::BaseError,     FaultClass::HandEye,
    FaultClass::ForceTorque, FaultClass::Camera,        FaultClass::JawFriction,
    FaultClass::CubeMechanics, FaultClass::Jams,        FaultClass::CubePose};
constexpr std::array<std::string_view, 9> kNames{
    "none", "base_error", "hand_eye", "ft", "camera", "jaw_friction", "cube_mechanics", "jams",
    "cube_pose"};

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  // A direction uniform on the sphere.
  Eigen::Vector3d unit() {
    std::normal_distribution<double> n;
    Eigen::Vector3d v(n(rng_), n(rng_), n(rng_));
    return v.norm() > 1e-9 ? v.normalized() : Eigen::Vector3d::UnitX();
  }
  const char* arm() { return uniform(0, 1) < 0.5 ? "arm1" : "arm2"; }

 private:
  std::mt19937_64 rng_;
};

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("[{:.9g}, {:.9g}, {:.9g}]", v.x(), v.y(), v.z());
}

// A pose error of `position_m` along one random direction and `angle_rad` about another.
std::string pose_error(Draw& d, double position_m, double angle_rad) {
  const Eigen::Vector3d p = position_m * d.unit();
  const Eigen::Vector3d rpy =
      robot::rpy_of(Eigen::AngleAxisd(angle_rad, d.unit()).toRotationMatrix());
  return fmt::format("{{arm: {}, position_m: {}, rpy_rad: {}}}", d.arm(), vec(p), vec(rpy));
}

std::string cube_pose(Draw& d, const Eigen::Isometry3d& home) {
  const double heading = d.uniform(-M_PI, M_PI);
  const double yaw = (d.uniform(0, 1) < 0.5 ? -3.0 : 3.0) * kDeg;
  const Eigen::Vector3d p =
      home.translation() + 0.005 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * home.linear();
  return fmt::format("cube: {{position_m: {}, rpy_rad: {}}}\n", vec(p), vec(robot::rpy_of(R)));
}

}  // namespace

std::span<const FaultClass> all_fault_classes() { return kClasses; }

std::string_view name(FaultClass c) { return kNames[static_cast<std::size_t>(c)]; }

FaultClass parse_fault_class(std::string_view text) {
  for (FaultClass c : kClasses)
    if (name(c) == text) return c;
  std::string known;
  for (std::string_view n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown fault class '" + std::string(text) + "' (classes: " +
                              known + ")");
}

std::string draw_faults(FaultClass c, std::uint64_t seed, const Eigen::Isometry3d& home) {
  Draw d(seed * 0x9E3779B97F4A7C15ULL + 17);  // its own stream, apart from the cell's noise
  std::string yaml = fmt::format("# fault class {}, drawn from seed {}\n", name(c), seed);
  switch (c) {
    case FaultClass::None:
      break;
    case FaultClass::BaseError:
      yaml += "faults:\n  base_error: " + pose_error(d, 0.002, 0.5 * kDeg) + "\n";
      break;
    case FaultClass::HandEye:
      yaml += "faults:\n  hand_eye: " + pose_error(d, 0.001, 0.3 * kDeg) + "\n";
      break;
    case FaultClass::ForceTorque: {
      const Eigen::Vector3d fb(d.uniform(-2, 2), d.uniform(-2, 2), d.uniform(-2, 2));
      const Eigen::Vector3d tb(d.uniform(-0.1, 0.1), d.uniform(-0.1, 0.1), d.uniform(-0.1, 0.1));
      yaml += fmt::format(
          "faults:\n  ft: {{force_noise_n: {:.9g}, torque_noise_nm: {:.9g}, force_bias_n: {}, "
          "torque_bias_nm: {}}}\n",
          d.uniform(0, 0.5), d.uniform(0, 0.02), vec(fb), vec(tb));
      break;
    }
    case FaultClass::Camera:
      yaml += fmt::format("faults:\n  camera: {{noise_std: {:.9g}, light_scale: {:.9g}}}\n",
                          d.uniform(0, 8), d.uniform(0.5, 1.3));
      break;
    case FaultClass::JawFriction:
      yaml += fmt::format("faults:\n  gripper: {{friction_scale: {:.9g}}}\n", d.uniform(0.5, 1.5));
      break;
    case FaultClass::CubeMechanics: {
      const CubeConfig nominal;
      yaml += fmt::format(
          "cube: {{size_error_m: {:.9g}, friction_torque_nm: {:.9g}, detent_torque_nm: {:.9g}, "
          "breakaway_torque_nm: {:.9g}}}\n",
          d.uniform(-0.0005, 0.0005), nominal.friction_torque_nm * d.uniform(0.5, 2.0),
          nominal.detent_torque_nm * d.uniform(0.5, 1.5),
          nominal.breakaway_torque_nm * d.uniform(0.7, 1.5));
      break;
    }
    case FaultClass::Jams:
      yaml += "cube: {jam_probability: 0.3}\n";
      break;
    case FaultClass::CubePose:
      yaml += cube_pose(d, home);
      break;
  }
  return yaml;
}

}  // namespace bimanip::sim
