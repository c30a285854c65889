#pragma once
// Seeded random scenes for the vision tests and benchmarks: scrambled cubes and camera poses.

#include <Eigen/Geometry>
#include <random>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/vision/cube_renderer.hpp"
#include "vision/facelet_tables.hpp"

namespace bimanip::vision::test {

inline std::array<int, 54> random_facelets(std::mt19937_64& rng) {
  cube::CubieCube c;
  std::uniform_int_distribution<int> face(0, 5), turns(1, 3);
  for (int i = 0; i < 30; ++i)
    cube::apply_face_turn(c, static_cast<cube::Face>(face(rng)), turns(rng));
  return detail::facelet_faces(c);
}

inline Eigen::Matrix3d small_rotation(std::mt19937_64& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  return Eigen::AngleAxisd(max_angle * u(rng), axis).toRotationMatrix();
}

// A camera in front of `face`, held upright (image down along the face's down axis), tilted and
// rolled a little, at `distance` metres from the cube's centre.
inline Eigen::Isometry3d photo_of_face(int face, double distance, std::mt19937_64& rng) {
  const FaceFrame& f = face_frame(face);
  Eigen::Matrix3d R_cube_camera;
  R_cube_camera.col(0) = f.right;
  R_cube_camera.col(1) = f.down;
  R_cube_camera.col(2) = -f.normal;
  const Eigen::Matrix3d tilt = small_rotation(rng, 0.35);
  Eigen::Isometry3d T_cube_camera = Eigen::Isometry3d::Identity();
  T_cube_camera.linear() = tilt * R_cube_camera;
  T_cube_camera.translation() = -distance * T_cube_camera.linear().col(2);
  return T_cube_camera.inverse();
}

inline effector::CameraIntrinsics intrinsics(int width, int height, double fx) {
  effector::CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = fx;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

}  // namespace bimanip::vision::test
