#pragma once
// Names of the MJCF elements that the generator writes and the cell looks up. One place, so a
// renamed body cannot silently disconnect a sensor.

#include <string>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::sim::names {

// Collision bits: cube geoms touch jaws and static geoms; jaws touch only the cube.
inline constexpr int kCubeBit = 1;
inline constexpr int kJawBit = 2;
inline constexpr int kStaticBit = 4;

inline std::string arm(effector::Arm a) { return std::string(effector::name(a)); }
inline std::string base(effector::Arm a) { return arm(a) + "_base"; }
inline std::string link(effector::Arm a, int j) { return arm(a) + "_link" + std::to_string(j + 1); }
inline std::string joint(effector::Arm a, int j) {
  return arm(a) + "_joint" + std::to_string(j + 1);
}
inline std::string motor(effector::Arm a, int j) {
  return arm(a) + "_motor" + std::to_string(j + 1);
}
inline std::string gripper(effector::Arm a) { return arm(a) + "_gripper"; }
inline std::string ft_site(effector::Arm a) { return arm(a) + "_ft"; }
inline std::string force_sensor(effector::Arm a) { return arm(a) + "_force"; }
inline std::string torque_sensor(effector::Arm a) { return arm(a) + "_torque"; }
inline std::string tool_site(effector::Arm a) { return arm(a) + "_tool"; }
inline std::string jaw(effector::Arm a, int k) { return arm(a) + "_jaw" + std::to_string(k); }
inline std::string jaw_motor(effector::Arm a, int k) {
  return arm(a) + "_jawmotor" + std::to_string(k);
}
// Jaw k's groove faces (0, 1): its tactile pads.
inline std::string pad(effector::Arm a, int k, int face) {
  return arm(a) + "_pad" + std::to_string(k) + "ab"[face];
}
inline std::string jaw_coupling(effector::Arm a) { return arm(a) + "_jawcoupling"; }
inline std::string eye_camera(effector::Arm a) { return arm(a) + "_eye"; }
inline constexpr const char* kGlobalCamera = "global";
// Observers for a run's video: the whole cell, and the cube close up.
inline constexpr const char* kCellCamera = "cell";
inline constexpr const char* kCloseupCamera = "closeup";

inline constexpr const char* kCube = "cube";
inline constexpr const char* kCubeFree = "cube_free";  // the cube's free joint
inline constexpr const char* kPedestal = "pedestal";   // the cube's post
inline constexpr const char* kTable = "table";         // the table under the workspace
inline constexpr const char* kCubeSkin =
    "cube_skin";  // the cubies and stickers: seen, never touched
inline std::string rotor(cube::Face f) { return std::string("cube_") + cube::face_letter(f); }
inline std::string rotor_hinge(cube::Face f) { return rotor(f) + "_hinge"; }
inline std::string rotor_lock(cube::Face f) { return rotor(f) + "_lock"; }
inline std::string rotor_box(cube::Face f) { return rotor(f) + "_box"; }
inline std::string middle_box(int axis) { return std::string("cube_mid_") + "xyz"[axis]; }
inline std::string cubie(int i) { return "cubie" + std::to_string(i); }
inline std::string sticker(int i) { return "sticker" + std::to_string(i); }

}  // namespace bimanip::sim::names
