#pragma once
// The cube frame F_o and its rotations (eq. 1 of the paper). F_o sits at the cube centre with
// the faces' outward normals R = +x, B = +y, U = +z, L = -x, F = -y, D = -z (U up, F towards
// the viewer, R to the right: the Singmaster picture). A clockwise quarter turn of a face, seen
// from outside it, is Rot(n, -pi/2) about that face's outward normal n.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "bimanip/cube/cubie_cube.hpp"

namespace bimanip::robot {

using cube::Face;

using cube::kAllFaces;

// Outward unit normal of `face` in F_o.
[[nodiscard]] Eigen::Vector3d face_normal(Face face);
[[nodiscard]] Face opposite(Face face);
// The face whose outward normal is nearest to `direction_in_cube` (any length).
[[nodiscard]] Face face_along(const Eigen::Vector3d& direction_in_cube);

// Eq. (1): oR(u, phi) = Rot(u, phi).
[[nodiscard]] Eigen::Matrix3d rotation(const Eigen::Vector3d& u, double phi);
// The rotation of the layer of `face` by `quarter_turns` clockwise quarter turns (1, 2, 3;
// negative = counter-clockwise), in F_o: Rot(n_face, -quarter_turns * pi/2).
[[nodiscard]] Eigen::Matrix3d face_turn_rotation(Face face, int quarter_turns);
// The signed angle of that turn about the face's outward normal, in (-pi, pi]; a half turn is pi
// or -pi as `prefer_positive` asks.
[[nodiscard]] double face_turn_angle(int quarter_turns, bool prefer_positive = false);

// The 24 rotations that map the cube onto itself (R_cube_rotated for each orientation), the
// identity first. Closed under composition and inversion.
[[nodiscard]] const std::array<Eigen::Matrix3d, 24>& cube_orientations();
// Index of R in cube_orientations(), or -1 when R is not one of them (within `tolerance`).
[[nodiscard]] int orientation_index(const Eigen::Matrix3d& R, double tolerance = 1e-9);
// The nearest of the 24 to any rotation (e.g. to snap a measured cube pose).
[[nodiscard]] int nearest_orientation(const Eigen::Matrix3d& R);

}  // namespace bimanip::robot
