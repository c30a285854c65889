#include "bimanip/plant/plant_cell.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bimanip::plant {

namespace {
constexpr double kGravity = 9.81;

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d from_rotation_vector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  return angle < 1e-12 ? Eigen::Matrix3d::Identity()
                       : Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

// Caps a spring's force at `limit` (Coulomb friction): returns the factor applied.
double friction_cap(double magnitude, double limit) {
  return magnitude > limit ? limit / magnitude : 1.0;
}
}  // namespace

PlantCell::PlantCell(robot::CellModel cell, PlantConfig config)
    : cell_(std::move(cell)),
      config_(std::move(config)),
      kin_{robot::ArmKinematics(cell_.arms[0]), robot::ArmKinematics(cell_.arms[1])},
      rng_(config_.seed) {
  if (!(config_.servo_period_s > 0) || config_.substeps < 1) {
    throw std::invalid_argument("plant: servo_period_s must be > 0 and substeps >= 1");
  }
  if (config_.face_axis_cube.norm() < 0.5)
    throw std::invalid_argument("plant: face_axis_cube must be a unit vector");
  config_.face_axis_cube.normalize();
  const Eigen::Isometry3d T =
      config_.use_cell_home ? cell_.T_world_cube_home : config_.T_world_cube;
  cube_p_ = holder_p_ = T.translation();
  cube_R_ = T.rotation();
  for (int a = 0; a < 2; ++a) {
    arms_[a].width = cell_.arms[a].gripper.max_width_m;
    arms_[a].command.gripper_width_m = arms_[a].width;
  }
  update_sensors();
}

Eigen::Isometry3d PlantCell::T_world_base_true(int a) const {
  return cell_.T_world_base[a] * config_.base_error[a];
}

Eigen::Isometry3d PlantCell::T_world_tool(Arm arm) const {
  const int a = index(arm);
  return T_world_base_true(a) * kin_[a].T_base_tool(arms_[a].q);
}

Eigen::Matrix3d PlantCell::R_world_layer(bool on_face) const {
  if (!on_face) return cube_R_;
  return cube_R_ * Eigen::AngleAxisd(theta_, config_.face_axis_cube).toRotationMatrix();
}

Eigen::Isometry3d PlantCell::T_world_cube() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = cube_R_;
  T.translation() = cube_p_;
  return T;
}

int PlantCell::quarter_turns() const {
  return static_cast<int>(std::lround(theta_ / (0.5 * std::numbers::pi)));
}

void PlantCell::write(Arm arm, const effector::ArmCommand& command) {
  if (!command.position.allFinite() || !command.velocity.allFinite() ||
      !std::isfinite(command.gripper_width_m) || !std::isfinite(command.gripper_max_force_n)) {
    throw std::invalid_argument(
        fmt::format("plant: {} command is not finite", effector::name(arm)));
  }
  arms_[index(arm)].command = command;
}

void PlantCell::set_joint_positions(Arm arm, const JointVector& q) {
  ArmState& s = arms_[index(arm)];
  s.q = q;
  s.qd.setZero();
  s.command.position = q;
  s.command.velocity.setZero();
  update_sensors();
}

void PlantCell::set_gripper_width(Arm arm, double width_m) {
  ArmState& s = arms_[index(arm)];
  s.width = s.command.gripper_width_m = width_m;
  s.width_rate = 0.0;
  update_sensors();
}

void PlantCell::place_cube(const Eigen::Vector3d& p_world) {
  cube_p_ = holder_p_ = p_world;
  cube_v_.setZero();
  holder_engaged_ = true;
  for (Grip& g : grips_) g.attached = false;
  update_sensors();
}

void PlantCell::knock_out(Arm arm) {
  grips_[index(arm)].attached = false;
  // Torn away across the jaws' closing direction, far enough to leave them.
  const Eigen::Matrix3d R = T_world_tool(arm).rotation();
  cube_p_ += R.col(0) * cell_.cube_size_m;
  cube_v_.setZero();
  holder_p_ = cube_p_;
  holder_engaged_ = true;
}

void PlantCell::slip(Arm arm, double open_m, double for_s) {
  ArmState& s = arms_[index(arm)];
  s.width += open_m;
  s.width_rate = 0.0;
  grips_[index(arm)].attached = false;
  slip_until_s_[index(arm)] = time_ + for_s;
  update_sensors();
}

void PlantCell::step() {
  const double h = config_.servo_period_s / config_.substeps;
  for (int i = 0; i < config_.substeps; ++i) substep(h);
  ++steps_;
  time_ = static_cast<double>(steps_) * config_.servo_period_s;
  update_sensors();
}

void PlantCell::substep(double h) {
  const double half = 0.5 * cell_.cube_size_m;
  Eigen::Vector3d f_cube = Eigen::Vector3d(0, 0, -kGravity * config_.cube_mass_kg);
  double tau_layer = 0.0;
  const Eigen::Vector3d axis_w = cube_R_ * config_.face_axis_cube;
  for (int a = 0; a < 2; ++a) {
    ArmState& s = arms_[a];
    Grip& grip = grips_[a];
    const robot::ArmKinematics& kin = kin_[a];
    const Eigen::Isometry3d T_wb = T_world_base_true(a);
    const Eigen::Isometry3d T_wt = T_wb * kin.T_base_tool(s.q);
    const robot::Jacobian J = kin.jacobian(s.q);
    const Eigen::Vector3d p_tool = T_wt.translation();
    const Eigen::Matrix3d R_tool = T_wt.rotation();
    const Eigen::Vector3d v_tool = T_wb.rotation() * (J.topRows<3>() * s.qd);
    const Eigen::Vector3d w_tool = T_wb.rotation() * (J.bottomRows<3>() * s.qd);
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();  // on the tool

    // Pads: the cube is between the jaws when the jaw centre is inside it.
    const Eigen::Vector3d p_local = cube_R_.transpose() * (p_tool - cube_p_);
    const bool between = p_local.cwiseAbs().maxCoeff() < half - 0.002;
    const double squeeze = between ? std::max(0.0, cell_.cube_size_m - s.width) : 0.0;
    const double pad = squeeze > 0 ? std::max(0.0, config_.pad_stiffness * 0.5 * squeeze -
                                                       config_.pad_damping * s.width_rate)
                                   : 0.0;
    s.pad_force = {pad, pad};
    // Jaw servo, its force capped by the commanded limit; the pads push the jaws apart.
    const double fmax =
        std::clamp(s.command.gripper_max_force_n, 0.0, cell_.arms[a].gripper.max_force_n);
    double f_act = std::clamp(config_.jaw_servo_stiffness * (s.command.gripper_width_m - s.width) -
                                  config_.jaw_servo_damping * s.width_rate,
                              -fmax, fmax);
    if (config_.gripper_stuck[a] && f_act > 0) f_act = 0.0;
    if (time_ < slip_until_s_[a]) f_act = 0.0;  // slipped: the jaws are not driven yet
    s.actuator_force = std::abs(f_act);
    s.width_rate += h * (f_act + pad) / config_.jaw_moving_mass;
    if (config_.gripper_stuck[a] && s.width_rate > 0) s.width_rate = 0.0;  // blocked: cannot open
    s.width += h * s.width_rate;
    const auto& gm = cell_.arms[a].gripper;
    if (s.width < gm.min_width_m || s.width > gm.max_width_m) {
      s.width = std::clamp(s.width, gm.min_width_m, gm.max_width_m);
      s.width_rate = 0.0;
    }

    // Grip: attach when the pads press, let go when they stop pressing or the cube has left.
    if (between && pad > 0.5 && !grip.attached) {
      grip.attached = true;
      grip.on_face = p_local.dot(config_.face_axis_cube) > cell_.cube_size_m / 6.0;
      const Eigen::Matrix3d R_L = R_world_layer(grip.on_face);
      grip.anchor_cube = R_L.transpose() * (p_tool - cube_p_);
      grip.R_anchor_tool = R_L.transpose() * R_tool;
    } else if (grip.attached && (!between || pad < 0.05)) {
      grip.attached = false;
    }
    if (grip.attached) {
      const Eigen::Matrix3d R_L = R_world_layer(grip.on_face);
      const Eigen::Vector3d w_layer =
          grip.on_face ? Eigen::Vector3d(theta_rate_ * axis_w) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d anchor_w = cube_p_ + R_L * grip.anchor_cube;
      const Eigen::Vector3d v_anchor = cube_v_ + w_layer.cross(anchor_w - cube_p_);
      const double mu_n = config_.jaw_friction * 2.0 * pad;
      // Translational stick-slip: past mu N the anchor slides so the spring carries mu N.
      Eigen::Vector3d stretch = anchor_w - p_tool;
      const double cap = friction_cap(config_.grip_stiffness * stretch.norm(), mu_n);
      if (cap < 1.0) {
        stretch *= cap;
        grip.anchor_cube = R_L.transpose() * (p_tool + stretch - cube_p_);
      }
      Eigen::Vector3d f =
          config_.grip_stiffness * stretch + config_.grip_damping * (v_anchor - v_tool);
      f *= friction_cap(f.norm(), mu_n);
      // Rotational stick-slip about any axis, friction torque mu N r.
      Eigen::Vector3d twist = rotation_vector(R_L * grip.R_anchor_tool * R_tool.transpose());
      const double mu_t = mu_n * config_.grip_torque_radius_m;
      const double cap_r = friction_cap(config_.grip_rot_stiffness * twist.norm(), mu_t);
      if (cap_r < 1.0) {
        twist *= cap_r;
        grip.R_anchor_tool = R_L.transpose() * from_rotation_vector(twist) * R_tool;
      }
      Eigen::Vector3d t =
          config_.grip_rot_stiffness * twist + config_.grip_rot_damping * (w_layer - w_tool);
      t *= friction_cap(t.norm(), mu_t);
      F += f;
      T += t;
      f_cube -= f;
      if (grip.on_face) tau_layer -= t.dot(axis_w) + (anchor_w - cube_p_).cross(f).dot(axis_w);
    }

    // Jaw tips hitting the cube (an unexpected contact): a penalty force out of the nearest face.
    for (double side : {-1.0, 1.0}) {
      const Eigen::Vector3d tip =
          p_tool + side * (0.5 * s.width + config_.tip_half_thickness_m) * R_tool.col(1);
      const Eigen::Vector3d tl = cube_R_.transpose() * (tip - cube_p_);
      if (tl.cwiseAbs().maxCoeff() >= half) continue;
      int axis = 0;
      (half - tl.cwiseAbs().array()).minCoeff(&axis);
      const double depth = half - std::abs(tl[axis]);
      const Eigen::Vector3d n = cube_R_.col(axis) * (tl[axis] < 0 ? -1.0 : 1.0);
      const double fn = std::max(
          0.0, config_.tip_stiffness * depth - config_.tip_damping * (v_tool - cube_v_).dot(n));
      F += fn * n;
      T += (tip - p_tool).cross(fn * n);
      f_cube -= fn * n;
    }
    contact_[a].force = F;
    contact_[a].torque = T;

    // Joint servo with torque limits; the contact wrench acts through J^T.
    Eigen::Matrix<double, 6, 1> w_base;
    w_base << T_wb.rotation().transpose() * F, T_wb.rotation().transpose() * T;
    const JointVector tau_ext = J.transpose() * w_base;
    const double wn = config_.servo_bandwidth_radps;
    for (int j = 0; j < effector::kArmDof; ++j) {
      const double I = config_.joint_inertia[j];
      const double kp = I * wn * wn, kd = 2.0 * config_.servo_damping_ratio * I * wn;
      const double limit = cell_.arms[a].joints[j].max_effort_nm;
      const double tau =
          std::clamp(kp * (s.command.position[j] - s.q[j]) + kd * (s.command.velocity[j] - s.qd[j]),
                     -limit, limit);
      s.effort[j] = tau;
      s.qdd[j] = (tau + tau_ext[j] - config_.joint_viscous_friction * s.qd[j]) / I;
      s.qd[j] += h * s.qdd[j];
      s.q[j] += h * s.qd[j];
    }
  }

  // Cube: holder (lets go when pulled away), table, then integrate.
  if (holder_engaged_) {
    f_cube += config_.holder_stiffness * (holder_p_ - cube_p_) - config_.holder_damping * cube_v_;
    if ((cube_p_ - holder_p_).norm() > config_.holder_release_m) holder_engaged_ = false;
  }
  const double below = config_.table_height_m - (cube_p_.z() - half);
  if (below > 0) {
    f_cube.z() += 1e4 * below - 50.0 * cube_v_.z();
    f_cube.head<2>() -= 5.0 * cube_v_.head<2>();
  }
  cube_v_ += h * f_cube / config_.cube_mass_kg;
  cube_p_ += h * cube_v_;

  // Face layer: detent, stick-slip friction and the jam at the start of a turn.
  const double quarter = 0.5 * std::numbers::pi;
  const double drive = tau_layer - config_.detent_torque_nm * std::sin(4.0 * theta_);
  const bool at_quarter = std::abs(theta_ - quarter * std::round(theta_ / quarter)) < 0.05;
  if (jam_active_) {
    // A push against the jammed direction frees the layer unless the jam is permanent.
    if (!config_.jam_permanent && tau_layer * jam_direction_ < -config_.wiggle_clear_torque_nm) {
      jam_active_ = false;
      ++turns_started_;
    }
  } else if (at_quarter && theta_rate_ == 0.0 && std::abs(drive) > config_.breakaway_torque_nm) {
    if (turns_started_ < config_.jammed_turns) {
      jam_active_ = true;
      jam_direction_ = drive > 0 ? 1.0 : -1.0;
    } else if (!turn_in_progress_) {
      turn_in_progress_ = true;
      ++turns_started_;
    }
  }
  const double breakaway = jam_active_ ? config_.jam_torque_nm : config_.breakaway_torque_nm;
  if (theta_rate_ == 0.0 && std::abs(drive) <= breakaway) {
    // stuck
  } else {
    const double dir =
        theta_rate_ != 0.0 ? (theta_rate_ > 0 ? 1.0 : -1.0) : (drive > 0 ? 1.0 : -1.0);
    const double next =
        theta_rate_ + h * (drive - dir * config_.kinetic_torque_nm) / config_.layer_inertia;
    theta_rate_ = (next * dir < 0.0) ? 0.0 : next;  // friction stops, never reverses
    theta_ += h * theta_rate_;
  }
  if (!at_quarter) turn_in_progress_ = false;
}

void PlantCell::update_sensors() {
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int a = 0; a < 2; ++a) {
    const ArmState& s = arms_[a];
    effector::ArmSensors& out = sensors_[a];
    out.joints.position = s.q;
    out.joints.velocity = s.qd;
    out.joints.effort = s.effort;
    out.gripper.width_m = s.width;
    out.gripper.velocity_mps = s.width_rate;
    out.gripper.force_n = s.actuator_force;
    for (int j = 0; j < 2; ++j) {
      out.gripper.jaw_normal_force_n[j] = s.pad_force[j];
      out.gripper.jaw_contact[j] = s.pad_force[j] > 0.2;
    }
    // Wrist F/T: contact wrench and the gripper's m (g - a), in F_s with moments about its origin.
    const Eigen::Isometry3d T_wb = T_world_base_true(a);
    const Eigen::Isometry3d T_wf = T_wb * kin_[a].T_base_flange(s.q);
    const Eigen::Isometry3d T_ws = T_wf * cell_.arms[a].T_flange_sensor;
    const Eigen::Vector3d p_tool = (T_wf * cell_.arms[a].T_flange_tool).translation();
    const Eigen::Vector3d a_com =
        T_wb.rotation() *
        kin_[a].flange_point_acceleration(
            s.q, s.qd, s.qdd, cell_.arms[a].T_flange_sensor * config_.gripper_com_sensor);
    const Eigen::Vector3d load =
        config_.gripper_mass_kg * (Eigen::Vector3d(0, 0, -kGravity) - a_com);
    const Eigen::Vector3d com = T_ws * config_.gripper_com_sensor;
    const Eigen::Vector3d f = contact_[a].force + load;
    const Eigen::Vector3d t = contact_[a].torque +
                              (p_tool - T_ws.translation()).cross(contact_[a].force) +
                              (com - T_ws.translation()).cross(load);
    const Eigen::Matrix3d R_sw = T_ws.rotation().transpose();
    out.wrist.force = R_sw * f + config_.ft_bias[a].force;
    out.wrist.torque = R_sw * t + config_.ft_bias[a].torque;
    if (config_.ft_noise_force_n > 0 || config_.ft_noise_torque_nm > 0) {
      for (int i = 0; i < 3; ++i) {
        out.wrist.force[i] += config_.ft_noise_force_n * noise(rng_);
        out.wrist.torque[i] += config_.ft_noise_torque_nm * noise(rng_);
      }
    }
  }
}

std::vector<effector::CameraInfo> PlantCell::cameras() const {
  effector::CameraInfo global;
  global.name = "global";
  global.intrinsics = {640, 480, 600.0, 600.0, 320.0, 240.0};
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // looking straight down, image x along world x
  global.T_world_camera.linear() = R;
  global.T_world_camera.translation() = Eigen::Vector3d(0.0, 0.0, 2.2);
  std::vector<effector::CameraInfo> all{global};
  // The eye-in-hand cameras where the arms really are (true bases, as the hardware sees them).
  for (int a = 0; a < 2; ++a) {
    effector::CameraInfo eye;
    eye.name = std::string(effector::name(effector::kArms[static_cast<std::size_t>(a)])) + "_eye";
    eye.intrinsics = global.intrinsics;
    eye.T_world_camera =
        T_world_base_true(a) * kin_[a].T_base_flange(arms_[a].q) * cell_.arms[a].T_flange_camera;
    all.push_back(eye);
  }
  return all;
}

effector::Image PlantCell::capture(std::string_view camera, effector::CameraInfo* info_out) {
  const auto all = cameras();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.name == camera; });
  if (it == all.end())
    throw std::invalid_argument(fmt::format("plant: no camera named '{}'", camera));
  const effector::CameraInfo& info = *it;
  if (info_out) *info_out = info;
  effector::Image img;
  img.width = info.intrinsics.width;
  img.height = info.intrinsics.height;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 60);
  const Eigen::Vector3d p =
      info.T_world_camera.inverse() * (cube_p_ + cube_R_.col(2) * 0.5 * cell_.cube_size_m);
  if (!config_.cube_visible || p.z() <= 0.05) return img;
  const double u = info.intrinsics.fx * p.x() / p.z() + info.intrinsics.cx;
  const double v = info.intrinsics.fy * p.y() / p.z() + info.intrinsics.cy;
  const double r = info.intrinsics.fx * 0.5 * cell_.cube_size_m / p.z();
  for (int y = std::max(0, static_cast<int>(v - r));
       y < std::min(img.height, static_cast<int>(v + r) + 1); ++y) {
    for (int x = std::max(0, static_cast<int>(u - r));
         x < std::min(img.width, static_cast<int>(u + r) + 1); ++x) {
      std::uint8_t* px = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      px[0] = 210;
      px[1] = 30;
      px[2] = 30;
    }
  }
  return img;
}

}  // namespace bimanip::plant
