#pragma once
// MuJoCo renders of the simulated cell for the vision tests: the cube placed at a given pose
// (no physics step, so it stays there), scrambled, seen by the global camera or by arm1's
// eye-in-hand camera from the run's viewing pose (0.3 m from the handling pose).

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/vision/cube_geometry.hpp"

namespace bimanip::vision::test {

struct SimView {
  effector::Image image;
  effector::CameraInfo camera;
  sim::CubeTruth truth;
};

inline std::vector<cube::FaceTurn> random_turns(std::mt19937_64& rng, int count = 25) {
  std::uniform_int_distribution<int> face(0, 5), turns(1, 3);
  std::vector<cube::FaceTurn> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    out.push_back({static_cast<cube::Face>(face(rng)), static_cast<std::uint8_t>(turns(rng))});
  return out;
}

inline const robot::CellModel& cell_model() {
  static const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  return model;
}

// The cube the MuJoCo cell renders: the cell model's (config/cell.yaml's cube.size).
inline const CubeGeometry& sim_cube() {
  static const CubeGeometry cube(cell_model().cube_size_m);
  return cube;
}

// The cube's home position turned by R (cube frame axes in the world).
inline Eigen::Isometry3d cube_at_home(const Eigen::Matrix3d& R,
                                      const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d T = cell_model().T_world_cube_home;
  T.linear() = R;
  T.translation() += offset;
  return T;
}

inline SimView render_sim_view(const Eigen::Isometry3d& T_world_cube,
                               const std::vector<cube::FaceTurn>& scramble,
                               const sim::CameraFault& fault = {}, std::uint64_t seed = 1,
                               bool eye_in_hand = false) {
  sim::SimConfig config;
  // Knobs for exploring camera set-ups by hand (the tests run the cell's defaults).
  if (const char* w = getenv("BIMANIP_SIM_WIDTH")) {
    config.image_width = std::atoi(w);
    config.image_height = config.image_width * 3 / 4;
  }
  if (const char* f = getenv("BIMANIP_SIM_FOVY")) config.camera_fovy_rad = std::atof(f);
  config.seed = seed;
  config.cube.T_world_cube = T_world_cube;
  config.cube.on_pedestal = false;
  config.faults.camera = fault;
  sim::SimCell cell(cell_model(), config);
  cell.scramble(scramble);
  SimView v;
  if (eye_in_hand) {
    const auto q = robot::default_cube_view_joints(cell_model());
    if (!q) throw std::runtime_error("arm1 cannot reach the cube viewing pose");
    cell.set_joint_positions(effector::Arm::A1, *q);
  }
  v.image = cell.capture(eye_in_hand ? "arm1_eye" : "global", &v.camera);
  v.truth = cell.cube_truth();
  return v;
}

// The region of `img` around the cube, scaled to 480x480 (for debugging images).
inline cv::Mat crop_to_cube(const cv::Mat& img, const SimView& v) {
  const Eigen::Vector3d p = v.camera.T_world_camera.inverse() * v.truth.T_world_cube.translation();
  const auto& k = v.camera.intrinsics;
  const int u = cvRound(k.fx * p.x() / p.z() + k.cx), w = cvRound(k.fy * p.y() / p.z() + k.cy);
  const int r = cvRound(1.5 * k.fx * sim_cube().edge() / p.z());
  const cv::Rect roi = cv::Rect(u - r, w - r, 2 * r, 2 * r) & cv::Rect(0, 0, img.cols, img.rows);
  cv::Mat big;
  cv::resize(img(roi), big, cv::Size(480, 480), 0, 0, cv::INTER_NEAREST);
  return big;
}

}  // namespace bimanip::vision::test
