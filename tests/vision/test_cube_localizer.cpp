// Localize on rendered scenes: random poses, lighting, clutter, a gripper, glare, blur and noise.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "localize_trials.hpp"

namespace bimanip::vision {
namespace {

TEST(CubeGeometry, StickersCover84PercentOfThePitch) {
  // The standard cube: 19 mm pitch, 16 mm stickers.
  EXPECT_DOUBLE_EQ(test::kTestCube.pitch(), 0.019);
  EXPECT_NEAR(test::kTestCube.sticker(), 0.016, 5e-5);
  const CubeGeometry big(0.07);
  EXPECT_DOUBLE_EQ(big.edge(), 0.07);
  EXPECT_DOUBLE_EQ(big.sticker(), 0.84 * big.pitch());
}

TEST(CubeGeometry, AnEdgeNotFiniteAndPositiveIsAnErrorNamingIt) {
  for (const double edge : {0.0, -test::kTestCube.edge(), std::nan(""), HUGE_VAL}) {
    try {
      (void)CubeGeometry(edge);
      FAIL() << edge << " accepted";
    } catch (const std::invalid_argument& e) {
      std::ostringstream value;
      value << edge;
      EXPECT_NE(
          std::string(e.what()).find("edge must be a finite length > 0 m, not " + value.str()),
          std::string::npos)
          << e.what();
    }
  }
}

TEST(CubeLocalizer, FindsTheCubeOrSaysItCannot) {
  const test::LocalizeTally t = test::run_localize_trials(50, 1, true);
  EXPECT_EQ(t.wrong, 0);
  EXPECT_GE(t.found, 32);  // 36 at this seed; the rest must be reported failures
}

TEST(CubeLocalizer, AnEmptySceneIsNoCube) {
  effector::CameraInfo camera;
  camera.intrinsics = test::intrinsics(640, 480, 600);
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(40, 90, 160));
  const CubePose p = localize_cube(img, camera, test::kTestCube);
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.failure, "no cube found");
}

// A random cube photographed face-on at F from `distance_m`.
CubeScene face_photo(double distance_m) {
  std::mt19937_64 rng(2);
  CubeScene scene{.geometry = test::kTestCube};
  scene.facelet_faces = test::random_facelets(rng);
  scene.intrinsics = test::intrinsics(640, 480, 600);
  scene.T_camera_cube = test::photo_of_face(cube::Face::F, distance_m, rng);
  return scene;
}

TEST(CubeLocalizer, OneFaceSeenIsAmbiguous) {
  const CubeScene scene = face_photo(0.4);
  effector::CameraInfo camera;
  camera.intrinsics = scene.intrinsics;
  const CubePose p = localize_cube(render_cube(scene, RenderOptions{}), camera, scene.geometry);
  EXPECT_FALSE(p.found);
  EXPECT_NE(p.failure.find("ambiguous"), std::string::npos) << p.failure;
}

// A hand that expects the cube near where its kinematics put it (a base off by half a degree and
// 2 mm: the cube about 5 mm and 1 degree from the expectation) resolves the one-face ambiguity;
// an expectation between two of the face's rotations matches none of them.
TEST(CubeLocalizer, OneFaceSeenIsReadNearAnExpectedPose) {
  const CubeScene scene = face_photo(0.25);
  effector::CameraInfo camera;
  camera.intrinsics = scene.intrinsics;
  camera.T_world_camera = Eigen::Translation3d(0.1, -0.2, 1.5) *
                          Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 0.2, 0).normalized());
  const cv::Mat image = render_cube(scene, RenderOptions{});
  const Eigen::Isometry3d truth = camera.T_world_camera * scene.T_camera_cube;
  LocalizeOptions o;
  o.expected_T_world_cube = Eigen::Translation3d(0.004, -0.003, 0.001) * truth *
                            Eigen::AngleAxisd(0.017, Eigen::Vector3d(0.3, 1, 0).normalized());
  const CubePose p = localize_cube(image, camera, scene.geometry, o);
  ASSERT_TRUE(p.found) << p.failure;
  EXPECT_LT((p.T_world_cube.translation() - truth.translation()).norm(), 0.002);
  EXPECT_LT(Eigen::AngleAxisd(p.T_world_cube.linear().transpose() * truth.linear()).angle(),
            M_PI / 180);
  o.expected_T_world_cube = truth * Eigen::AngleAxisd(M_PI / 4, face_frame(cube::Face::F).normal);
  const CubePose between = localize_cube(image, camera, scene.geometry, o);
  EXPECT_FALSE(between.found);
  EXPECT_NE(between.failure.find("near the expected"), std::string::npos) << between.failure;
}

}  // namespace
}  // namespace bimanip::vision
