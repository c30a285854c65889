// Localize on rendered scenes: random poses, lighting, clutter, a gripper, glare, blur and noise.

#include <gtest/gtest.h>

#include "localize_trials.hpp"

namespace bimanip::vision {
namespace {

TEST(CubeLocalizer, FindsTheCubeOrSaysItCannot) {
  const test::LocalizeTally t = test::run_localize_trials(50, 1, true);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_GE(t.found, 32);  // 36 at this seed; the rest must be reported failures
}

TEST(CubeLocalizer, AnEmptySceneIsNoCube) {
  effector::CameraInfo camera;
  camera.intrinsics = test::intrinsics(640, 480, 600);
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(40, 90, 160));
  const CubePose p = localize_cube(img, camera);
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.failure, "no cube found");
}

TEST(CubeLocalizer, OneFaceSeenIsAmbiguous) {
  std::mt19937_64 rng(2);
  CubeScene scene;
  scene.facelet_faces = test::random_facelets(rng);
  scene.intrinsics = test::intrinsics(640, 480, 600);
  scene.T_camera_cube = test::photo_of_face(cube::Face::F, 0.4, rng);
  effector::CameraInfo camera;
  camera.intrinsics = scene.intrinsics;
  RenderOptions o;
  const CubePose p = localize_cube(render_cube(scene, o), camera);
  EXPECT_FALSE(p.found);
  EXPECT_NE(p.failure.find("ambiguous"), std::string::npos) << p.failure;
}

}  // namespace
}  // namespace bimanip::vision
