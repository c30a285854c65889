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

TEST(CubeLocalizer, OneFaceSeenIsAmbiguous) {
  std::mt19937_64 rng(2);
  CubeScene scene{.geometry = test::kTestCube};
  scene.facelet_faces = test::random_facelets(rng);
  scene.intrinsics = test::intrinsics(640, 480, 600);
  scene.T_camera_cube = test::photo_of_face(cube::Face::F, 0.4, rng);
  effector::CameraInfo camera;
  camera.intrinsics = scene.intrinsics;
  RenderOptions o;
  const CubePose p = localize_cube(render_cube(scene, o), camera, scene.geometry);
  EXPECT_FALSE(p.found);
  EXPECT_NE(p.failure.find("ambiguous"), std::string::npos) << p.failure;
}

}  // namespace
}  // namespace bimanip::vision
