// The simulated cell: MuJoCo model and data, the joint and gripper servos of the driver, the
// cube mechanism, sensors and cameras, behind CellHardware.
#include "bimanip/sim/sim_cell.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "sim/cube_mechanism.hpp"
#include "sim/mjcf_compile.hpp"
#include "sim/mjcf_generator.hpp"
#include "sim/mjcf_names.hpp"
#include "sim/mujoco_errors.hpp"
#include "sim/renderer.hpp"
#include "sim/sensors.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;
using effector::kArmDof;

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::logic_error("cell MJCF has no element '" + name + "'");
  return id;
}

Eigen::Isometry3d pose_of(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
  return T;
}

// Per arm: where its joints, motors, jaws and sensors live in MuJoCo's arrays.
struct ArmIds {
  std::array<int, kArmDof> qpos{}, dof{}, motor{};
  std::array<int, 2> jaw_qpos{}, jaw_dof{}, jaw_motor{};
  int tool_site = -1, eye_camera = -1, gripper_body = -1;
  ArmSensorIds sensors;
};

}  // namespace

struct SimCell::Impl {
  robot::CellModel model;
  SimConfig config;
  std::string xml;
  ModelPtr m;
  DataPtr d;
  std::unique_ptr<CubeMechanism> cube;
  std::array<ArmIds, 2> ids;
  std::array<effector::ArmCommand, 2> command;
  std::array<effector::ArmSensors, 2> sensors;
  std::array<ForceTorqueNoise, 2> ft_noise;
  std::mt19937_64 pixel_rng;
  std::unique_ptr<Renderer> renderer;
  int global_camera = -1;
  int hold_eq = -1;
  double gripper_mass = 0;

  Impl(const robot::CellModel& cell, const SimConfig& cfg)
      : model(cell),
        config(cfg),
        xml(generate_mjcf(cell, cfg)),
        m(compile_mjcf(xml, "the generated cell MJCF")),
        d(mj_makeData(m.get())),
        ft_noise{ForceTorqueNoise(cfg.faults.ft, cfg.seed * 3 + 1),
                 ForceTorqueNoise(cfg.faults.ft, cfg.seed * 3 + 2)},
        pixel_rng(cfg.seed * 3 + 3) {
    cube = std::make_unique<CubeMechanism>(m.get(), cfg.cube, cfg.seed);
    for (Arm a : effector::kArms) {
      ArmIds& id = ids[index(a)];
      for (int j = 0; j < kArmDof; ++j) {
        const int joint = id_of(m.get(), mjOBJ_JOINT, names::joint(a, j));
        id.qpos[j] = m->jnt_qposadr[joint];
        id.dof[j] = m->jnt_dofadr[joint];
        id.motor[j] = id_of(m.get(), mjOBJ_ACTUATOR, names::motor(a, j));
      }
      for (int k = 0; k < 2; ++k) {
        const int joint = id_of(m.get(), mjOBJ_JOINT, names::jaw(a, k));
        id.jaw_qpos[k] = m->jnt_qposadr[joint];
        id.jaw_dof[k] = m->jnt_dofadr[joint];
        id.jaw_motor[k] = id_of(m.get(), mjOBJ_ACTUATOR, names::jaw_motor(a, k));
      }
      id.tool_site = id_of(m.get(), mjOBJ_SITE, names::tool_site(a));
      id.eye_camera = id_of(m.get(), mjOBJ_CAMERA, names::eye_camera(a));
      id.gripper_body = id_of(m.get(), mjOBJ_BODY, names::gripper(a));
      id.sensors = find_arm_sensors(m.get(), a);
      const robot::GripperModel& g = model.arms[index(a)].gripper;
      for (int k = 0; k < 2; ++k) d->qpos[id.jaw_qpos[k]] = g.max_width_m / 2;
      command[index(a)].gripper_width_m = g.max_width_m;
      command[index(a)].gripper_max_force_n =
          std::min(command[index(a)].gripper_max_force_n, g.max_force_n);
    }
    gripper_mass = m->body_subtreemass[ids[0].gripper_body];
    global_camera = id_of(m.get(), mjOBJ_CAMERA, names::kGlobalCamera);
    hold_eq = mj_name2id(m.get(), mjOBJ_EQUALITY, "cube_hold");
    mj_forward(m.get(), d.get());
    for (Arm a : effector::kArms) {
      command[index(a)].position = joint_positions(a);
      command[index(a)].velocity.setZero();
      read_sensors(a);
    }
  }

  [[nodiscard]] effector::JointVector joint_positions(Arm a) const {
    effector::JointVector q;
    for (int j = 0; j < kArmDof; ++j) q[j] = d->qpos[ids[index(a)].qpos[j]];
    return q;
  }

  // The driver's joint servo: PD around the reference with velocity feed-forward, plus the
  // gravity and Coriolis torques of its own model of arm and gripper (MuJoCo's bias forces of
  // the arm's tree: the load in the jaws is not known to it).
  void servo(Arm a) {
    const ArmIds& id = ids[index(a)];
    const effector::ArmCommand& c = command[index(a)];
    const robot::ArmModel& am = model.arms[index(a)];
    for (int j = 0; j < kArmDof; ++j) {
      const double q = d->qpos[id.qpos[j]];
      const double qd = d->qvel[id.dof[j]];
      double tau = config.servo.kp[j] * (c.position[j] - q) +
                   config.servo.kd[j] * (c.velocity[j] - qd) + d->qfrc_bias[id.dof[j]];
      const double limit = am.joints[j].max_effort_nm;
      tau = std::clamp(tau, -limit, limit);
      d->ctrl[id.motor[j]] = tau;
    }
    // Each jaw is servoed to half the commanded width; the force limit caps the grip. A width
    // below the object's squeezes it at the force limit (the jaws' travel stops at min width).
    const double f_max = std::clamp(c.gripper_max_force_n, 0.0, am.gripper.max_force_n);
    const double half = std::clamp(c.gripper_width_m, 0.0, am.gripper.max_width_m) / 2;
    for (int k = 0; k < 2; ++k) {
      const double s = d->qpos[id.jaw_qpos[k]];
      const double sd = d->qvel[id.jaw_dof[k]];
      const double f = config.servo.gripper_kp * (half - s) - config.servo.gripper_kd * sd;
      d->ctrl[id.jaw_motor[k]] = std::clamp(f, -f_max, f_max);
    }
  }

  // The cube axis both gripping hands agree on: each gripper whose two pads touch the cube
  // votes for the cube axis nearest its approach direction.
  [[nodiscard]] int gripped_axis() const {
    int vote = -1;
    const Eigen::Isometry3d T_world_cube =
        pose_of(d->xpos + 3 * cube->core_body(), d->xmat + 9 * cube->core_body());
    for (Arm a : effector::kArms) {
      const effector::GripperState& g = sensors[index(a)].gripper;
      if (!g.jaw_contact[0] || !g.jaw_contact[1]) continue;
      const Eigen::Isometry3d T_world_tool = pose_of(d->site_xpos + 3 * ids[index(a)].tool_site,
                                                     d->site_xmat + 9 * ids[index(a)].tool_site);
      const Eigen::Vector3d approach =
          T_world_cube.linear().transpose() * T_world_tool.linear().col(2);
      int axis = 0;
      approach.cwiseAbs().maxCoeff(&axis);
      if (vote >= 0 && vote != axis) return -1;  // hands disagree: keep the current axis
      vote = axis;
    }
    return vote;
  }

  void read_sensors(Arm a) {
    const ArmIds& id = ids[index(a)];
    effector::ArmSensors& s = sensors[index(a)];
    for (int j = 0; j < kArmDof; ++j) {
      s.joints.position[j] = d->qpos[id.qpos[j]];
      s.joints.velocity[j] = d->qvel[id.dof[j]];
      s.joints.effort[j] = d->ctrl[id.motor[j]];
    }
    s.wrist = wrist_wrench(d.get(), id.sensors);
    ft_noise[index(a)].apply(s.wrist);
    s.gripper.width_m = d->qpos[id.jaw_qpos[0]] + d->qpos[id.jaw_qpos[1]];
    s.gripper.velocity_mps = d->qvel[id.jaw_dof[0]] + d->qvel[id.jaw_dof[1]];
    s.gripper.force_n = -d->ctrl[id.jaw_motor[0]];  // positive while squeezing
    read_tactile(m.get(), d.get(), id.sensors, s.gripper);
  }

  void step() {
    mj_step1(m.get(), d.get());
    for (Arm a : effector::kArms) servo(a);
    cube->before_step(d.get());
    mj_step2(m.get(), d.get());
    for (Arm a : effector::kArms) read_sensors(a);
    cube->after_step(d.get(), gripped_axis());
  }

  // The camera's MuJoCo id; throws std::invalid_argument naming the cameras there are.
  [[nodiscard]] int camera_id(std::string_view name) const {
    const int cam = mj_name2id(m.get(), mjOBJ_CAMERA, std::string(name).c_str());
    if (cam >= 0) return cam;
    std::string have;
    for (int c = 0; c < m->ncam; ++c)
      have += std::string(c == 0 ? "" : ", ") + mj_id2name(m.get(), mjOBJ_CAMERA, c);
    throw std::invalid_argument("no camera '" + std::string(name) + "' (have " + have + ")");
  }

  // Created at the first image: a run without one needs no EGL.
  Renderer& renderer_for_cameras() {
    if (!renderer)
      renderer = std::make_unique<Renderer>(m.get(), config.image_width, config.image_height);
    return *renderer;
  }

  [[nodiscard]] effector::CameraInfo camera_info(int cam) const {
    effector::CameraInfo info;
    info.name = mj_id2name(m.get(), mjOBJ_CAMERA, cam);
    info.intrinsics.width = config.image_width;
    info.intrinsics.height = config.image_height;
    const double fovy = m->cam_fovy[cam] * M_PI / 180.0;
    info.intrinsics.fy = 0.5 * config.image_height / std::tan(fovy / 2);
    info.intrinsics.fx = info.intrinsics.fy;
    // OpenGL's principal point is the viewport's middle; in pixel coordinates whose integers are
    // pixel centres (OpenCV's, the contract's) that is half a pixel less.
    info.intrinsics.cx = 0.5 * config.image_width - 0.5;
    info.intrinsics.cy = 0.5 * config.image_height - 0.5;
    Eigen::Isometry3d T = pose_of(d->cam_xpos + 3 * cam, d->cam_xmat + 9 * cam);
    T.linear() = T.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    info.T_world_camera = T;
    return info;
  }
};

SimCell::SimCell(const robot::CellModel& model, const SimConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
SimCell::~SimCell() = default;

double SimCell::servo_period_s() const { return impl_->m->opt.timestep; }
double SimCell::time_s() const { return impl_->d->time; }
const effector::ArmSensors& SimCell::read(Arm arm) const { return impl_->sensors[index(arm)]; }

void SimCell::write(Arm arm, const effector::ArmCommand& command) {
  if (!command.position.allFinite() || !command.velocity.allFinite() ||
      !std::isfinite(command.gripper_width_m) || !std::isfinite(command.gripper_max_force_n)) {
    throw std::invalid_argument(std::string(effector::name(arm)) +
                                ": command has a non-finite value");
  }
  impl_->command[index(arm)] = command;
}

void SimCell::step() { impl_->step(); }

std::vector<effector::CameraInfo> SimCell::cameras() const {
  std::vector<effector::CameraInfo> out;
  out.reserve(static_cast<std::size_t>(impl_->m->ncam));
  for (int c = 0; c < impl_->m->ncam; ++c) out.push_back(impl_->camera_info(c));
  return out;
}

effector::Image SimCell::capture(std::string_view camera, effector::CameraInfo* info_out) {
  const int cam = impl_->camera_id(camera);
  effector::Image image;
  image.width = impl_->config.image_width;
  image.height = impl_->config.image_height;
  impl_->renderer_for_cameras().render(impl_->m.get(), impl_->d.get(), cam, image.rgb);
  const double sigma = impl_->config.faults.camera.noise_std;
  if (sigma > 0) {
    std::normal_distribution<double> noise(0.0, sigma);
    for (auto& px : image.rgb)
      px = static_cast<std::uint8_t>(std::clamp(px + noise(impl_->pixel_rng), 0.0, 255.0));
  }
  if (info_out != nullptr) *info_out = impl_->camera_info(cam);
  return image;
}

effector::Image SimCell::render(std::string_view camera, int width, int height,
                                const std::string& caption) {
  const int cam = impl_->camera_id(camera);
  effector::Image image;
  image.width = width;
  image.height = height;
  impl_->renderer_for_cameras().render(impl_->m.get(), impl_->d.get(), cam, width, height,
                                       image.rgb, caption);
  return image;
}

void SimCell::set_joint_positions(Arm arm, const effector::JointVector& q) {
  Impl& s = *impl_;
  for (int j = 0; j < kArmDof; ++j) {
    s.d->qpos[s.ids[index(arm)].qpos[j]] = q[j];
    s.d->qvel[s.ids[index(arm)].dof[j]] = 0.0;
  }
  s.command[index(arm)].position = q;
  s.command[index(arm)].velocity.setZero();
  mj_forward(s.m.get(), s.d.get());
  s.read_sensors(arm);
}

void SimCell::set_cube_position(const Eigen::Vector3d& position) {
  Impl& s = *impl_;
  const int joint = mj_name2id(s.m.get(), mjOBJ_JOINT, names::kCubeFree);
  if (joint < 0) throw std::logic_error("set_cube_position: the model has no cube free joint");
  const int q = s.m->jnt_qposadr[joint], v = s.m->jnt_dofadr[joint];
  for (int i = 0; i < 3; ++i) s.d->qpos[q + i] = position[i];
  for (int i = 0; i < 6; ++i) s.d->qvel[v + i] = 0.0;
  mj_forward(s.m.get(), s.d.get());
}

void SimCell::scramble(std::span<const cube::FaceTurn> turns) {
  for (const cube::FaceTurn& t : turns) impl_->cube->apply_turn(t);
}

CubeTruth SimCell::cube_truth() const {
  const Impl& s = *impl_;
  CubeTruth t;
  t.state = s.cube->state();
  t.shown_facelets = s.cube->stickers().facelets();
  t.T_world_cube =
      pose_of(s.d->xpos + 3 * s.cube->core_body(), s.d->xmat + 9 * s.cube->core_body());
  for (int f = 0; f < cube::kFaces; ++f) t.layer_angle_rad[f] = s.cube->layer_angle(s.d.get(), f);
  t.turning_face = s.cube->free_face();
  t.completed_quarter_turns = s.cube->quarter_turns();
  t.jams = s.cube->jams();
  return t;
}

Eigen::Isometry3d SimCell::real_base_pose(Arm arm) const {
  return sim::real_base_pose(impl_->model, impl_->config, arm);
}

Eigen::Isometry3d SimCell::T_world_tool(Arm arm) const {
  const int site = impl_->ids[index(arm)].tool_site;
  return pose_of(impl_->d->site_xpos + 3 * site, impl_->d->site_xmat + 9 * site);
}

double SimCell::gripper_mass_kg() const { return impl_->gripper_mass; }

effector::Wrench SimCell::gripper_gravity_wrench(Arm arm) const {
  const Impl& s = *impl_;
  const ArmIds& id = s.ids[index(arm)];
  const int site = mj_name2id(s.m.get(), mjOBJ_SITE, names::ft_site(arm).c_str());
  const Eigen::Isometry3d T_world_sensor =
      pose_of(s.d->site_xpos + 3 * site, s.d->site_xmat + 9 * site);
  const Eigen::Vector3d com_world(s.d->subtree_com + 3 * id.gripper_body);
  const Eigen::Vector3d g(s.m->opt.gravity[0], s.m->opt.gravity[1], s.m->opt.gravity[2]);
  const Eigen::Matrix3d R_sensor_world = T_world_sensor.linear().transpose();
  effector::Wrench w;
  w.force = R_sensor_world * (s.gripper_mass * g);
  w.torque = (R_sensor_world * (com_world - T_world_sensor.translation())).cross(w.force);
  return w;
}

std::array<int, 2> SimCell::contacts_and_constraints() const {
  return {impl_->d->ncon, impl_->d->nefc};
}

std::vector<ContactTruth> SimCell::contacts() const {
  const mjModel* m = impl_->m.get();
  mjData* d = impl_->d.get();
  std::vector<ContactTruth> out;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    // One body tree with itself: the cube's layers on each other, an arm's jaws on each other.
    if (m->body_rootid[m->geom_bodyid[con.geom1]] == m->body_rootid[m->geom_bodyid[con.geom2]])
      continue;
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    out.push_back({geom_name(m, con.geom1), geom_name(m, con.geom2), con.dist, f[0]});
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.normal_force_n > b.normal_force_n; });
  return out;
}

const std::string& SimCell::mjcf() const { return impl_->xml; }

std::span<const double> SimCell::qpos() const {
  return {impl_->d->qpos, static_cast<std::size_t>(impl_->m->nq)};
}

std::vector<std::string> SimCell::qpos_names() const {
  const mjModel* m = impl_->m.get();
  std::vector<std::string> names(static_cast<std::size_t>(m->nq));
  for (int j = 0; j < m->njnt; ++j) {
    const int adr = m->jnt_qposadr[j];
    const int width = j + 1 < m->njnt ? m->jnt_qposadr[j + 1] - adr : m->nq - adr;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string base = name != nullptr ? name : "joint" + std::to_string(j);
    for (int k = 0; k < width; ++k)
      names[static_cast<std::size_t>(adr + k)] = width == 1 ? base : fmt::format("{}.{}", base, k);
  }
  return names;
}

void SimCell::debug_twist_layer(cube::Face face, double torque_nm, bool hold_core) {
  impl_->cube->set_test_twist(face, torque_nm);
  if (impl_->hold_eq >= 0) impl_->m->eq_active[impl_->hold_eq] = hold_core ? 1 : 0;
}

}  // namespace bimanip::sim
