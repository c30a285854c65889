// Writes the cell's MJCF from the CellModel. Each arm joint becomes a body whose frame is the
// joint frame (T_parent_joint) and whose hinge turns about the model's axis, so MuJoCo's forward
// kinematics is the model's by construction. Inertias are given explicitly (visual geoms carry
// no mass); only jaw pads, cube boxes and static geoms collide.
#include "sim/mjcf_generator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bimanip/robot/pose.hpp"
#include "sim/cube_geometry.hpp"
#include "sim/mjcf_names.hpp"
#include "sim/sticker_cube.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;

// The post under the cube is narrower than the middle layer, so no layer's turn about a
// horizontal axis rubs on it.
constexpr double kPedestalHalf = 0.008;
// The video's observer cameras: 40 degrees vertical.
constexpr double kObserverFovyRad = 0.7;
// MuJoCo combines a contact's friction as the larger of the two geoms': the cube's is low, so
// the jaw pads' friction (and the slip fault that scales it) decides the grip.
constexpr double kCubeFriction = 0.01;
// The jaw groove's plates (how thick they are does not matter to the grasp).
constexpr double kGrooveThickness = 0.003;

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os.precision(10);
  os << v.x() << ' ' << v.y() << ' ' << v.z();
  return os.str();
}

std::string pose_attrs(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  std::ostringstream os;
  os.precision(10);
  os << "pos=\"" << vec(T.translation()) << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y()
     << ' ' << q.z() << '"';
  return os.str();
}

// OpenCV camera frame (z forward, y down) to MuJoCo's (looks along -z, y up).
Eigen::Isometry3d to_mujoco_camera(const Eigen::Isometry3d& T_cv) {
  Eigen::Isometry3d T = T_cv;
  T.linear() = T_cv.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}

std::string rgba_of(cube::Face f) {
  switch (f) {
    case cube::Face::U:
      return "0.95 0.95 0.95 1";  // white
    case cube::Face::R:
      return "0.85 0.05 0.05 1";  // red
    case cube::Face::F:
      return "0.05 0.65 0.15 1";  // green
    case cube::Face::D:
      return "0.95 0.85 0.05 1";  // yellow
    case cube::Face::L:
      return "1.0 0.45 0.0 1";  // orange
    case cube::Face::B:
      return "0.05 0.2 0.85 1";  // blue
  }
  return "1 0 1 1";
}

void check_arm(const robot::ArmModel& arm, const std::string& who) {
  if (static_cast<int>(arm.joints.size()) != effector::kArmDof) {
    throw std::invalid_argument(who + ": the cell simulates " + std::to_string(effector::kArmDof) +
                                "-joint arms, the model has " + std::to_string(arm.joints.size()));
  }
  if (arm.links.size() != arm.joints.size()) {
    throw std::invalid_argument(who + ": " + std::to_string(arm.links.size()) +
                                " link inertias for " + std::to_string(arm.joints.size()) +
                                " joints");
  }
  for (std::size_t j = 0; j < arm.joints.size(); ++j) {
    const robot::JointModel& jm = arm.joints[j];
    const std::string jn = who + " joint " + std::to_string(j + 1) + " '" + jm.name + "'";
    if (jm.axis.norm() < 1e-9) throw std::invalid_argument(jn + ": zero axis");
    if (!(jm.lower_rad < jm.upper_rad))
      throw std::invalid_argument(jn + ": lower limit not below upper");
    if (!(arm.links[j].mass_kg > 0))
      throw std::invalid_argument(jn + ": link mass must be positive");
    if ((arm.links[j].diagonal_inertia.array() <= 0).any()) {
      throw std::invalid_argument(jn + ": link inertia must be positive");
    }
  }
  if (!(arm.gripper.min_width_m > 0 && arm.gripper.min_width_m < arm.gripper.max_width_m)) {
    throw std::invalid_argument(who + ": gripper widths must satisfy 0 < min < max");
  }
}

class Writer {
 public:
  Writer(const robot::CellModel& model, const SimConfig& config) : model_(model), config_(config) {}

  std::string run() {
    for (Arm a : effector::kArms) check_arm(model_.arms[index(a)], std::string(effector::name(a)));
    if (!(model_.cube_size_m > 0.01 && model_.cube_size_m < 1.0)) {
      throw std::invalid_argument("cell model: cube_size_m must be in (0.01, 1) m");
    }
    header();
    os_ << "<worldbody>\n";
    world_static();
    for (Arm a : effector::kArms) arm(a);
    cube();
    os_ << "</worldbody>\n";
    exclusions();
    equalities();
    actuators();
    sensors();
    os_ << "</mujoco>\n";
    return os_.str();
  }

 private:
  void header() {
    const double light = config_.faults.camera.light_scale;
    os_.precision(10);
    os_ << "<mujoco model=\"bimanip_cell\">\n"
        << "<compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
        << "<option timestep=\"" << config_.servo_period_s << "\" gravity=\"0 0 -9.81\"/>\n"
        << "<size njmax=\"600\" nconmax=\"120\"/>\n"
        << "<visual><global offwidth=\"" << config_.image_width << "\" offheight=\""
        << config_.image_height << "\"/><quality shadowsize=\"0\" offsamples=\"0\"/>"
        << "<headlight ambient=\"" << 0.35 * light << ' ' << 0.35 * light << ' ' << 0.35 * light
        << "\" diffuse=\"" << 0.45 * light << ' ' << 0.45 * light << ' ' << 0.45 * light
        << "\" specular=\"0.1 0.1 0.1\"/></visual>\n"
        << "<default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\" solref=\"0.004 1\" "
           "solimp=\"0.95 0.99 0.001\"/></default>\n";
  }

  void world_static() {
    const double light = config_.faults.camera.light_scale;
    os_ << "<light directional=\"true\" pos=\"0 0 4\" dir=\"0.2 0.3 -1\" diffuse=\"" << 0.5 * light
        << ' ' << 0.5 * light << ' ' << 0.5 * light << "\"/>\n";
    os_ << "<geom name=\"floor\" type=\"plane\" size=\"4 4 0.1\" rgba=\"0.55 0.55 0.5 1\" "
           "contype=\""
        << names::kStaticBit << "\" conaffinity=\"" << names::kCubeBit << "\"/>\n";
    if (config_.cube.on_table) {
      if (!config_.table) throw std::invalid_argument("cube.on_table: the config has no table");
      check_rests_on_table(cube_start(), *config_.table, cube_size(), "cube.position_m");
    }
    // The post stands under the cube's start, or under the handling pose where a cube that
    // starts on the table is brought.
    const Eigen::Isometry3d T_cube =
        config_.cube.on_table ? model_.T_world_cube_home : cube_start();
    if (config_.cube.on_pedestal) {
      const double top = T_cube.translation().z() - cube_size() / 2;
      if (top > 0.01) {
        Eigen::Vector3d c = T_cube.translation();
        c.z() = top / 2;
        os_ << "<geom name=\"" << names::kPedestal << "\" type=\"box\" size=\"" << kPedestalHalf
            << " " << kPedestalHalf << " " << top / 2 << "\" pos=\"" << vec(c)
            << "\" rgba=\"0.3 0.3 0.35 1\" contype=\"" << names::kStaticBit << "\" conaffinity=\""
            << names::kCubeBit << "\"/>\n";
      }
    }
    if (config_.table) {  // static like the floor and the post: the cube rests on it
      // Grey: on a tan one the eye cameras lost an orange face's outline against it (6 of 20 final
      // looks read no pose). Its top collides as a plane: MuJoCo's box-box collider gave the cube
      // on a table box contacts a metre deep at some yaws (seed 5: the cube shot 15 m up). Nothing
      // in the cell goes below the top, so the plane's extent beyond the table changes nothing; the
      // slab under it is seen, never touched.
      const ObstacleBox& t = *config_.table;
      const Eigen::Vector3d top =
          t.T_world_box.translation() + Eigen::Vector3d(0, 0, t.half_extents_m.z());
      os_ << "<geom name=\"" << names::kTable << "\" type=\"plane\" size=\"" << t.half_extents_m.x()
          << ' ' << t.half_extents_m.y() << " 0.1\" pos=\"" << vec(top)
          << "\" rgba=\"0.42 0.44 0.46 1\" contype=\"" << names::kStaticBit << "\" conaffinity=\""
          << (names::kCubeBit | names::kJawBit) << "\"/>\n";
      os_ << "<geom name=\"" << names::kTable << "_slab\" type=\"box\" size=\""
          << t.half_extents_m.x() << ' ' << t.half_extents_m.y() << ' '
          << t.half_extents_m.z() - 0.0005 << "\" pos=\""
          << vec(t.T_world_box.translation() - Eigen::Vector3d(0, 0, 0.0005))
          << "\" rgba=\"0.42 0.44 0.46 1\" contype=\"0\" conaffinity=\"0\"/>\n";
    }
    // Fixed boxes: the cube and the jaws meet them (the arms' links meet nothing here).
    for (const ObstacleBox& b : config_.obstacles) {
      const Eigen::Quaterniond q(b.T_world_box.linear());
      os_ << "<geom name=\"" << b.name << "\" type=\"box\" size=\"" << vec(b.half_extents_m)
          << "\" pos=\"" << vec(b.T_world_box.translation()) << "\" quat=\"" << q.w() << " "
          << q.x() << " " << q.y() << " " << q.z() << "\" rgba=\"0.75 0.55 0.25 1\" contype=\""
          << names::kStaticBit << "\" conaffinity=\"" << (names::kCubeBit | names::kJawBit)
          << "\"/>\n";
    }
    // The global camera looks at the cube's home from the front, above; with a table, at the
    // table's middle from 1.1 m in front and 1.2 m above its top, the whole table in view.
    const Eigen::Vector3d home = model_.T_world_cube_home.translation();
    if (config_.table) {
      const Eigen::Vector3d top = config_.table->T_world_box.translation() +
                                  Eigen::Vector3d(0.0, 0.0, config_.table->half_extents_m.z());
      camera(names::kGlobalCamera, look_at(top + Eigen::Vector3d(0.0, -1.1, 1.2), top),
             config_.camera_fovy_rad);
    } else {
      camera(names::kGlobalCamera, look_at(home + Eigen::Vector3d(0.0, -0.9, 0.55), home),
             config_.camera_fovy_rad);
    }
    // Observers for a video, no sensors: the cell camera frames both arms whole (bases, columns,
    // elbows; 16:9 at this fovy) from the front, 12 degrees up; the close-up frames the cube at
    // home and at the turning site 12 cm above it, from the front, 35 degrees up.
    const Eigen::Vector3d middle(
        0.5 * (model_.T_world_base[0].translation().x() + model_.T_world_base[1].translation().x()),
        home.y(), 0.7 * home.z());
    const double reach = std::abs(model_.T_world_base[1].translation().x() -
                                  model_.T_world_base[0].translation().x());
    const double elevation = 12.0 * M_PI / 180.0;
    camera(names::kCellCamera,
           look_at(middle + 1.24 * reach *
                                Eigen::Vector3d(0.0, -std::cos(elevation), std::sin(elevation)),
                   middle),
           kObserverFovyRad);
    const Eigen::Vector3d site = home + Eigen::Vector3d(0.0, 0.0, 0.06);
    camera(names::kCloseupCamera, look_at(site + Eigen::Vector3d(0.0, -0.37, 0.26), site),
           kObserverFovyRad);
  }

  // A camera at `eye` looking at `target`, image x horizontal (OpenCV frame: z along the axis).
  static Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
    const Eigen::Vector3d z = (target - eye).normalized();                     // optical axis
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // image right
    const Eigen::Vector3d y = z.cross(x);                                      // image down
    Eigen::Isometry3d T_cv = Eigen::Isometry3d::Identity();
    T_cv.linear() << x, y, z;
    T_cv.translation() = eye;
    return T_cv;
  }

  void camera(const std::string& name, const Eigen::Isometry3d& T_parent_cv, double fovy_rad) {
    os_ << "<camera name=\"" << name << "\" " << pose_attrs(to_mujoco_camera(T_parent_cv))
        << " fovy=\"" << fovy_rad * 180.0 / M_PI << "\"/>\n";  // fovy is in degrees
  }

  void inertial(const robot::LinkInertia& li) {
    os_ << "<inertial pos=\"" << vec(li.com) << "\" mass=\"" << li.mass_kg << "\" diaginertia=\""
        << vec(li.diagonal_inertia) << "\"/>\n";
  }

  // Where the eye camera really sits on the flange: the model's mount with the hand-eye error.
  [[nodiscard]] Eigen::Isometry3d real_flange_camera(Arm a) const {
    const Eigen::Isometry3d& T = model_.arms[index(a)].T_flange_camera;
    const HandEyeError& e = config_.faults.hand_eye;
    return e.arm == a ? T * robot::pose_from_xyz_rpy(e.position_m, e.rpy_rad) : T;
  }

  void arm(Arm a) {
    const robot::ArmModel& am = model_.arms[index(a)];
    os_ << "<body name=\"" << names::base(a) << "\" "
        << pose_attrs(real_base_pose(model_, config_, a))
        << ">\n<geom type=\"cylinder\" size=\"0.15 0.05\" pos=\"0 0 0.05\" rgba=\"0.25 0.25 0.3 "
           "1\"/>\n";
    for (int j = 0; j < effector::kArmDof; ++j) {
      const robot::JointModel& jm = am.joints[j];
      os_ << "<body name=\"" << names::link(a, j) << "\" " << pose_attrs(jm.T_parent_joint)
          << ">\n";
      os_ << "<joint name=\"" << names::joint(a, j) << "\" type=\"hinge\" axis=\""
          << vec(jm.axis.normalized()) << "\" range=\"" << jm.lower_rad << ' ' << jm.upper_rad
          << "\" armature=\"" << config_.servo.armature[j] << "\" damping=\"2\"/>\n";
      inertial(am.links[j]);
      // A capsule from this joint to the next one (or to the sensor), for the eye only.
      const Eigen::Vector3d to = j + 1 < effector::kArmDof
                                     ? am.joints[j + 1].T_parent_joint.translation()
                                     : am.T_flange_sensor.translation();
      if (to.norm() > 1e-4) {
        os_ << "<geom type=\"capsule\" size=\"" << (j < 3 ? 0.06 : 0.04) << "\" fromto=\"0 0 0 "
            << vec(to) << "\" rgba=\"0.9 0.45 0.1 1\"/>\n";
      } else {
        os_ << "<geom type=\"sphere\" size=\"" << (j < 3 ? 0.07 : 0.045)
            << "\" rgba=\"0.9 0.45 0.1 1\"/>\n";
      }
    }
    camera(names::eye_camera(a), real_flange_camera(a), config_.camera_fovy_rad);
    gripper(a, am);
    for (int j = 0; j < effector::kArmDof; ++j) os_ << "</body>\n";
    os_ << "</body>\n";
  }

  // One jaw: the V-groove of the gripper model (robot/arm_model.hpp), its apex line on the jaw's
  // slide axis at half the width, along the approach over the jaw depth; its two faces are the
  // only gripper geoms that collide (the tactile pads). Jaw `k` sits on side s = +1 / -1 of the
  // tool's y axis; a face runs from the apex along (+-1, -s)/sqrt(2) in the tool's x-y plane, so
  // the groove opens towards the other jaw and takes a cube edge parallel to the approach.
  void jaw(Arm a, int k, const robot::GripperModel& g) {
    if (g.groove_face_m <= 0.0) return flat_jaw(a, k, g);
    const double s = k == 0 ? 1.0 : -1.0;
    const double depth = g.jaw_depth_m;
    const double face = g.groove_face_m;
    os_ << "<body name=\"" << names::jaw(a, k) << "\">\n"
        << "<joint name=\"" << names::jaw(a, k) << "\" type=\"slide\" axis=\"0 " << s
        << " 0\" range=\"" << g.min_width_m / 2 << ' ' << g.max_width_m / 2
        << "\" damping=\"5\"/>\n"
        << "<inertial pos=\"0 " << s * 0.005 << " 0\" mass=\"" << config_.jaw_mass_kg
        << "\" diaginertia=\"2e-5 2e-5 2e-5\"/>\n";
    for (int side = 0; side < 2; ++side) {
      const double x = side == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d along = Eigen::Vector3d(x, -s, 0).normalized();  // apex -> lip
      const Eigen::Vector3d out = Eigen::Vector3d(x, s, 0).normalized();     // away from the cube
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(std::atan2(along.y(), along.x()), Eigen::Vector3d::UnitZ())
                       .toRotationMatrix();
      T.translation() = along * (face / 2) + out * (kGrooveThickness / 2);
      os_ << "<geom name=\"" << names::pad(a, k, side) << "\" type=\"box\" size=\"" << face / 2
          << ' ' << kGrooveThickness / 2 << ' ' << depth / 2 << "\" " << pose_attrs(T)
          << " rgba=\"0.1 0.1 0.1 1\" contype=\"" << names::kJawBit << "\" conaffinity=\""
          << names::kCubeBit << "\" friction=\""
          << config_.pad_friction * config_.faults.gripper.friction_scale << " 0.005 0.0001\"/>\n";
    }
    // The finger behind the groove, up to the palm (seen, not colliding).
    const double back = kGrooveThickness * std::sqrt(2.0);
    os_ << "<geom type=\"box\" size=\"" << face / std::sqrt(2.0) << ' ' << back / 2 << ' '
        << 0.75 * depth << "\" pos=\"0 " << s * back / 2 << ' ' << -0.25 * depth
        << "\" rgba=\"0.6 0.6 0.65 1\"/>\n"
        << "</body>\n";
  }

  // A flat jaw (groove_face 0: the closed-chain bench's pads for face grasps): a 15 mm square
  // pad (one layer) in the tool's x-z plane, as two halves side by side (the sensors read two
  // pad geoms per jaw).
  void flat_jaw(Arm a, int k, const robot::GripperModel& g) {
    const double s = k == 0 ? 1.0 : -1.0;  // jaw 0 on +y, jaw 1 on -y of the tool frame
    const double pad = std::min(0.015, model_.cube_size_m / 3 - 0.004);
    const double depth = g.jaw_depth_m;
    os_ << "<body name=\"" << names::jaw(a, k) << "\">\n"
        << "<joint name=\"" << names::jaw(a, k) << "\" type=\"slide\" axis=\"0 " << s
        << " 0\" range=\"" << g.min_width_m / 2 << ' ' << g.max_width_m / 2
        << "\" damping=\"5\"/>\n"
        << "<inertial pos=\"0 " << s * 0.005 << " " << -depth / 2 << "\" mass=\""
        << config_.jaw_mass_kg << "\" diaginertia=\"2e-5 2e-5 2e-5\"/>\n";
    for (int half = 0; half < 2; ++half)
      os_ << "<geom name=\"" << names::pad(a, k, half) << "\" type=\"box\" size=\"" << pad / 4
          << " 0.0025 " << pad / 2 << "\" pos=\"" << (half == 0 ? 1 : -1) * pad / 4 << ' '
          << s * 0.0025 << " 0\" rgba=\"0.1 0.1 0.1 1\" contype=\"" << names::kJawBit
          << "\" conaffinity=\"" << names::kCubeBit << "\" friction=\""
          << config_.pad_friction * config_.faults.gripper.friction_scale << " 0.005 0.0001\"/>\n";
    os_ << "<geom type=\"box\" size=\"0.01 0.004 " << depth / 2 << "\" pos=\"0 " << s * 0.009 << ' '
        << -depth / 2 << "\" rgba=\"0.6 0.6 0.65 1\"/>\n"
        << "</body>\n";
  }

  void gripper(Arm a, const robot::ArmModel& am) {
    const Eigen::Isometry3d T_sensor_tool = am.T_flange_sensor.inverse() * am.T_flange_tool;
    const double depth = am.gripper.jaw_depth_m;
    os_ << "<body name=\"" << names::gripper(a) << "\" " << pose_attrs(am.T_flange_sensor) << ">\n"
        << "<site name=\"" << names::ft_site(a) << "\" size=\"0.01\"/>\n"
        << "<inertial pos=\"" << vec(T_sensor_tool.translation() / 2) << "\" mass=\""
        << config_.gripper_mass_kg << "\" diaginertia=\"0.004 0.004 0.003\"/>\n"
        << "<body name=\"" << names::gripper(a) << "_tool\" " << pose_attrs(T_sensor_tool) << ">\n"
        << "<site name=\"" << names::tool_site(a) << "\" size=\"0.005\"/>\n"
        << "<geom type=\"box\" size=\"0.03 " << am.gripper.max_width_m / 2 + 0.012
        << " 0.012\" pos=\"0 0 " << -(depth + 0.012) << "\" rgba=\"0.2 0.2 0.22 1\"/>\n";
    for (int k = 0; k < 2; ++k) jaw(a, k, am.gripper);
    os_ << "</body>\n</body>\n";
  }

  [[nodiscard]] Eigen::Isometry3d cube_start() const {
    return config_.cube.T_world_cube.value_or(model_.T_world_cube_home);
  }

  // The real cube's edge: the model's, off by the configured error.
  [[nodiscard]] double cube_size() const { return model_.cube_size_m + config_.cube.size_error_m; }

  void cube() {
    const double s = cube_size();
    const double t = s / 3;
    const double m = config_.cube.mass_kg;
    const std::string collide = "contype=\"" + std::to_string(names::kCubeBit) +
                                "\" conaffinity=\"" +
                                std::to_string(names::kJawBit | names::kStaticBit) + "\"";
    const std::string idle = "contype=\"0\" conaffinity=\"0\"";
    auto slab_size = [&](int axis) {
      Eigen::Vector3d h = Eigen::Vector3d::Constant(s / 2);
      h[axis] = t / 2;
      return vec(h);
    };
    os_ << "<body name=\"" << names::kCube << "\" " << pose_attrs(cube_start()) << ">\n"
        << "<freejoint name=\"" << names::kCubeFree << "\"/>\n"
        << "<inertial pos=\"0 0 0\" mass=\"" << m / 2 << "\" diaginertia=\""
        << vec(Eigen::Vector3d::Constant(m / 2 * s * s / 6)) << "\"/>\n";
    // The middle slab of each axis; only the active axis's one collides (see cube_mechanism).
    for (int axis = 0; axis < 3; ++axis) {
      os_ << "<geom name=\"" << names::middle_box(axis) << "\" type=\"box\" size=\""
          << slab_size(axis) << "\" group=\"3\" rgba=\"0 0 0 0\" friction=\"" << kCubeFriction
          << " 0.005 0.0001\" " << (axis == 2 ? collide : idle) << "/>\n";
    }
    // The visual geoms (81) in a body of their own that collides with nothing (see exclusions()):
    // MuJoCo 2.2 has no body-level collision masks, so in the core's body every one of them was
    // filtered against every jaw and static geom at every step.
    os_ << "<body name=\"" << names::kCubeSkin << "\">\n";
    const auto& grid = cubie_grid();
    for (std::size_t i = 0; i < grid.size(); ++i) {
      os_ << "<geom name=\"" << names::cubie(static_cast<int>(i)) << "\" type=\"box\" size=\""
          << vec(Eigen::Vector3d::Constant(t / 2 - 0.0004)) << "\" pos=\""
          << vec(grid[i].cast<double>() * t) << "\" rgba=\"0.05 0.05 0.05 1\"/>\n";
    }
    for (int i = 0; i < kStickers; ++i) {
      const StickerPlace p = sticker_place(i);
      // A thin sticker (0.04 mm) whose outer face lies on the cube's nominal face (cube_size_m
      // across): one standing out of it, or whose sides show, biases a camera's pose fit.
      Eigen::Vector3d half = Eigen::Vector3d::Constant(0.42 * t);
      half[axis_of(p.normal)] = 0.00002;
      const Eigen::Vector3d pos =
          p.cubie.cast<double>() * t + p.normal.cast<double>() * (t / 2 - 0.00002);
      os_ << "<geom name=\"" << names::sticker(i) << "\" type=\"box\" size=\"" << vec(half)
          << "\" pos=\"" << vec(pos) << "\" rgba=\"" << rgba_of(static_cast<cube::Face>(i / 9))
          << "\"/>\n";
    }
    os_ << "</body>\n";
    for (int f = 0; f < cube::kFaces; ++f) {
      const auto face = static_cast<cube::Face>(f);
      const Eigen::Vector3i n = face_normal(face);
      const int axis = axis_of(n);
      os_ << "<body name=\"" << names::rotor(face) << "\">\n"
          << "<joint name=\"" << names::rotor_hinge(face) << "\" type=\"hinge\" axis=\""
          << vec(n.cast<double>()) << "\" frictionloss=\"" << config_.cube.friction_torque_nm
          << "\" damping=\"0.02\" armature=\"1e-4\"/>\n"
          << "<inertial pos=\"" << vec(n.cast<double>() * t) << "\" mass=\"" << m / 12
          << "\" diaginertia=\"" << vec(Eigen::Vector3d::Constant(m / 12 * s * s / 6)) << "\"/>\n"
          << "<geom name=\"" << names::rotor_box(face) << "\" type=\"box\" size=\""
          << slab_size(axis) << "\" pos=\"" << vec(n.cast<double>() * t)
          << "\" group=\"3\" rgba=\"0 0 0 0\" friction=\"" << kCubeFriction << " 0.005 0.0001\" "
          << (axis == 2 ? collide : idle) << "/>\n"
          << "</body>\n";
    }
    os_ << "</body>\n";
  }

  // The skin against every other body: body pairs excluded here are skipped before any geom pair.
  void exclusions() {
    std::vector<std::string> bodies = {"world", names::kCube};
    for (int f = 0; f < cube::kFaces; ++f)
      bodies.push_back(names::rotor(static_cast<cube::Face>(f)));
    for (Arm a : effector::kArms) {
      bodies.push_back(names::base(a));
      for (int j = 0; j < effector::kArmDof; ++j) bodies.push_back(names::link(a, j));
      bodies.push_back(names::gripper(a));
      bodies.push_back(names::gripper(a) + "_tool");
      for (int k = 0; k < 2; ++k) bodies.push_back(names::jaw(a, k));
    }
    os_ << "<contact>\n";
    for (const std::string& b : bodies) {
      os_ << "<exclude body1=\"" << names::kCubeSkin << "\" body2=\"" << b << "\"/>\n";
    }
    os_ << "</contact>\n";
  }

  void equalities() {
    os_ << "<equality>\n";
    for (int f = 0; f < cube::kFaces; ++f) {
      const auto face = static_cast<cube::Face>(f);
      os_ << "<joint name=\"" << names::rotor_lock(face) << "\" joint1=\""
          << names::rotor_hinge(face)
          << "\" polycoef=\"0 0 0 0 0\" solref=\"0.004 1\" solimp=\"0.99 0.999 0.001\"/>\n";
    }
    for (Arm a : effector::kArms) {
      os_ << "<joint name=\"" << names::jaw_coupling(a) << "\" joint1=\"" << names::jaw(a, 1)
          << "\" joint2=\"" << names::jaw(a, 0) << "\" polycoef=\"0 1 0 0 0\"/>\n";
    }
    // Test hook: pins the core at its start pose (see SimCell::debug_twist_layer).
    os_ << "<weld name=\"cube_hold\" body1=\"" << names::kCube << "\" active=\"false\"/>\n";
    os_ << "</equality>\n";
  }

  void actuators() {
    os_ << "<actuator>\n";
    for (Arm a : effector::kArms) {
      for (int j = 0; j < effector::kArmDof; ++j) {
        os_ << "<motor name=\"" << names::motor(a, j) << "\" joint=\"" << names::joint(a, j)
            << "\"/>\n";
      }
      for (int k = 0; k < 2; ++k) {
        os_ << "<motor name=\"" << names::jaw_motor(a, k) << "\" joint=\"" << names::jaw(a, k)
            << "\"/>\n";
      }
    }
    os_ << "</actuator>\n<sensor>\n";
  }

  void sensors() {
    for (Arm a : effector::kArms) {
      os_ << "<force name=\"" << names::force_sensor(a) << "\" site=\"" << names::ft_site(a)
          << "\"/>\n"
          << "<torque name=\"" << names::torque_sensor(a) << "\" site=\"" << names::ft_site(a)
          << "\"/>\n";
    }
    os_ << "</sensor>\n";
  }

  const robot::CellModel& model_;
  const SimConfig& config_;
  std::ostringstream os_;
};

}  // namespace

Eigen::Isometry3d real_base_pose(const robot::CellModel& model, const SimConfig& config,
                                 effector::Arm arm) {
  Eigen::Isometry3d T = model.T_world_base[index(arm)];
  const BaseCalibrationError& e = config.faults.base_error;
  if (e.arm != arm) return T;
  return T * robot::pose_from_xyz_rpy(e.position_m, e.rpy_rad);
}

std::string generate_mjcf(const robot::CellModel& model, const SimConfig& config) {
  return Writer(model, config).run();
}

}  // namespace bimanip::sim
