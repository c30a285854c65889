#pragma once
// Seeded random scenes for the vision tests and benchmarks: scrambled cubes and camera poses.

#include <Eigen/Geometry>
#include <random>

#include "bimanip/cube/random_cube.hpp"
#include "bimanip/vision/cube_renderer.hpp"
#include "vision/facelet_faces.hpp"

namespace bimanip::vision::test {

// The cube of the rendered test scenes: a standard 57 mm cube, the size of the cubes in the test
// data (and of config/cell.yaml's cube, which the CLI commands use).
inline constexpr CubeGeometry kTestCube{0.057};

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
inline Eigen::Isometry3d photo_of_face(cube::Face face, double distance, std::mt19937_64& rng) {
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

namespace bimanip::vision::test {

// A cube resting on the table (any face down, any heading, tilted up to 8° as if held), seen by
// a 640x480 global camera from 0.3-0.5 m, 25-65° above the table, not necessarily centred.
struct LocalizeScene {
  CubeScene scene;
  effector::CameraInfo camera{};
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
};

inline LocalizeScene random_localize_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LocalizeScene s{.scene{.geometry = kTestCube}};
  s.scene.facelet_faces = random_facelets(rng);
  s.scene.intrinsics = intrinsics(640, 480, 600);
  s.camera.name = "global";
  s.camera.intrinsics = s.scene.intrinsics;
  // Face-down choice: a quarter or half turn about x or y, then any heading about z.
  std::uniform_int_distribution<int> down(0, 5);
  const int d = down(rng);
  const Eigen::Matrix3d face_down =
      d < 4 ? Eigen::AngleAxisd(d * M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()
            : Eigen::AngleAxisd((d == 4 ? 1 : -1) * M_PI / 2, Eigen::Vector3d::UnitY())
                  .toRotationMatrix();
  s.T_world_cube.linear() = small_rotation(rng, 0.14) *
                            Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d::UnitZ()) * face_down;
  s.T_world_cube.translation() = Eigen::Vector3d(0.4 + 0.1 * u(rng), 0.1 * u(rng), 0.0285);
  const double azimuth = M_PI * u(rng), elevation = (45.0 + 20.0 * u(rng)) * M_PI / 180.0;
  const Eigen::Vector3d dir(std::cos(elevation) * std::cos(azimuth),
                            std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const double distance = 0.4 + 0.1 * u(rng);
  const Eigen::Vector3d eye = s.T_world_cube.translation() + distance * dir;
  const Eigen::Vector3d target =
      s.T_world_cube.translation() + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
  s.camera.T_world_camera = Eigen::Isometry3d::Identity();
  s.camera.T_world_camera.linear() << x, z.cross(x), z;
  s.camera.T_world_camera.translation() = eye;
  s.scene.T_camera_cube = s.camera.T_world_camera.inverse() * s.T_world_cube;
  return s;
}

}  // namespace bimanip::vision::test
