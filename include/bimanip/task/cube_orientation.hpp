#pragma once
// The 24 orientations a cube can take in the world (rotations mapping its axes onto the world's
// axes), the outward normals of its faces in F_o, and how a face turn made by rotating the
// two-layer (f2) side turns the cube as a whole.
//
// Cube frame F_o: x towards R, y towards B, z towards U (so F faces -y, D -z, L -x).

#include <Eigen/Geometry>
#include <array>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::task {

inline constexpr int kOrientations = 24;

// Outward unit normal of `face` in the cube frame.
Eigen::Vector3d face_normal(cube::Face face);
cube::Face opposite(cube::Face face);
// The face whose outward normal is `n` (a signed unit axis).
cube::Face face_along(const Eigen::Vector3d& n);

// R_world_cube of orientation `index` (0 is the identity).
const Eigen::Matrix3d& orientation_matrix(int index);
int orientation_index(const Eigen::Matrix3d& R_world_cube);

// The orientation after the cube turns as a whole by `quarter_turns` right-handed quarter turns
// about the world direction of `face`'s normal.
int rotated_orientation(int orientation, cube::Face face, int quarter_turns);

}  // namespace bimanip::task
