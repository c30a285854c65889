#pragma once
// The robot model in one place: each arm's kinematic chain, limits, inertias and gripper, and
// the cell (bases in the world, cube size). Loaded from one YAML file (config/cell.yaml) that
// both the kinematics (robot/) and the MuJoCo model (sim/) are made from.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace bimanip::robot {

// A revolute joint. Its frame at q = 0 is T_parent_joint relative to the previous joint's
// frame (the first joint's parent is the arm's base frame F_b); it rotates about `axis`
// (a unit vector in its own frame). This is URDF's joint description, so any chain fits.
struct JointModel {
  std::string name;
  Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double max_velocity_radps = 1.0;
  double max_acceleration_radps2 = 2.0;
  double max_effort_nm = 100.0;
};

// Inertia of the link that a joint moves, in that joint's frame.
struct LinkInertia {
  double mass_kg = 1.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d diagonal_inertia = Eigen::Vector3d::Constant(0.01);
};

// Parallel-jaw gripper. Tool frame F_e: origin at the jaw centre, z along the approach
// direction, y along the jaw-closing direction. Each jaw is a 90-degree V-groove along the
// approach (the paper's corner-shaped jaws): a cube edge parallel to the approach sits in it, so
// two jaws closing along a face diagonal hold the cube by two opposite edges. Widths are measured
// apex to apex (a cube of size s held that way: s * sqrt(2)).
struct GripperModel {
  double min_width_m = 0.053;
  double max_width_m = 0.091;
  double max_force_n = 60.0;
  double jaw_depth_m = 0.03;     // how far the jaws reach along the approach direction
  double groove_face_m = 0.014;  // width of each of the groove's two faces, from the apex
                                 // (0: flat pads, the closed-chain bench's jaws for face grasps)
  // What hangs below the wrist F/T sensor (housing and jaws), for the controller's gravity
  // compensation: its mass and its centre of mass in the sensor frame F_s (0 kg: none known).
  double mass_kg = 0.0;
  Eigen::Vector3d com_sensor_m = Eigen::Vector3d::Zero();
};

struct ArmModel {
  std::string name;
  std::vector<JointModel> joints;  // six for the IRp-6; any count for generic solvers
  std::vector<LinkInertia> links;  // one per joint
  // Collision capsule radius of each link (the segment from its joint to the next; the last one
  // runs from the flange to the jaws). For grasp feasibility and the MJCF's geometry.
  std::vector<double> link_radius_m;
  Eigen::Isometry3d T_flange_sensor = Eigen::Isometry3d::Identity();  // F/T sensor frame F_s
  Eigen::Isometry3d T_flange_tool = Eigen::Isometry3d::Identity();    // tool (jaw centre) F_e
  Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();  // eye-in-hand camera F_c
  GripperModel gripper;
};

struct CellModel {
  std::array<ArmModel, 2> arms;
  std::array<Eigen::Isometry3d, 2> T_world_base{Eigen::Isometry3d::Identity(),
                                                Eigen::Isometry3d::Identity()};
  // The cube's edge: every layer takes it from here. load_cell_model requires cube.size; this
  // default (the paper's 57 mm cube) is for cells built in code.
  double cube_size_m = 0.057;
  Eigen::Isometry3d T_world_cube_home = Eigen::Isometry3d::Identity();  // where the cube is handled
};

}  // namespace bimanip::robot
