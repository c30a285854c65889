#pragma once
// The cube's orientations in the world, on robot/'s cube frames (F_o: R = +x, B = +y, U = +z):
// an orientation is an index into robot::cube_orientations() used as R_world_cube, and a face
// turn made by the two-layer (f2) side turns the cube as a whole to another one of them.

#include <Eigen/Geometry>

#include "bimanip/robot/cube_frames.hpp"

namespace bimanip::task {

inline constexpr int kOrientations = 24;

using robot::face_along;
using robot::face_normal;
using robot::opposite;

// R_world_cube of orientation `index` (0 is the identity).
const Eigen::Matrix3d& orientation_matrix(int index);

// The orientation after the cube turns as a whole by `quarter_turns` right-handed quarter turns
// about the world direction of `face`'s outward normal.
int rotated_orientation(int orientation, cube::Face face, int quarter_turns);

}  // namespace bimanip::task
