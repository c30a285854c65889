// Face grids found in rendered photos of single faces, and six such photos read to a cube.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "bimanip/vision/face_reader.hpp"
#include "bimanip/vision/grid_detector.hpp"
#include "scenes.hpp"

namespace bimanip::vision {
namespace {

TEST(GridDetector, FindsTheFaceInUprightPhotos) {
  std::mt19937_64 rng(3);
  int found = 0, right = 0;
  const int total = 30;
  for (int trial = 0; trial < total; ++trial) {
    CubeScene scene{.geometry = test::kTestCube};
    scene.facelet_faces = test::random_facelets(rng);
    const auto face = static_cast<cube::Face>(trial % 6);
    const bool hd = trial % 10 == 0;  // a few full-HD photos, most VGA
    scene.intrinsics = hd ? test::intrinsics(1920, 1080, 1500) : test::intrinsics(640, 480, 550);
    scene.T_camera_cube = test::photo_of_face(face, hd ? 0.18 : 0.16, rng);
    RenderOptions o = RenderOptions::random(static_cast<std::uint64_t>(trial));
    const cv::Mat img = render_cube(scene, o);
    const auto grids = detect_face_grids(img);
    if (getenv("BIMANIP_VISION_DEBUG"))
      cv::imwrite("/tmp/face" + std::to_string(trial) + ".png", draw_face_grids(img, grids));
    if (grids.empty()) {
      std::printf("trial %d: no grid\n", trial);
      continue;
    }
    ++found;
    const FaceGrid g = upright(grids.front());
    bool ok = true;
    for (int i = 0; i < 9; ++i) {
      const Eigen::Vector3d p =
          scene.T_camera_cube * sticker_centre(scene.geometry, face, i / 3, i % 3);
      const cv::Point2d expected(scene.intrinsics.fx * p.x() / p.z() + scene.intrinsics.cx,
                                 scene.intrinsics.fy * p.y() / p.z() + scene.intrinsics.cy);
      ok = ok && cv::norm(g.centres[i] - expected) < 0.1 * g.pitch_px;
    }
    if (!ok) std::printf("trial %d: wrong centres\n", trial);
    right += ok ? 1 : 0;
  }
  std::printf("upright photos: %d of %d found, %d with every sticker centre right\n", found, total,
              right);
  EXPECT_EQ(found, total);
  EXPECT_EQ(right, found);
}

TEST(FaceReader, ReadsScrambledCubesFromSixPhotos) {
  std::mt19937_64 rng(5);
  int right = 0, reported = 0;
  const int total = 6;
  for (int trial = 0; trial < total; ++trial) {
    CubeScene scene{.geometry = test::kTestCube};
    scene.facelet_faces = test::random_facelets(rng);
    scene.intrinsics = test::intrinsics(640, 480, 600);
    std::array<cv::Mat, 6> photos;
    // One camera: its colour cast is common to the six photos; light, clutter and noise are not.
    const auto cast = RenderOptions::random(100 + trial).cast;
    for (const cube::Face face : cube::kAllFaces) {
      const int f = cube::face_ordinal(face);
      scene.T_camera_cube = test::photo_of_face(face, 0.2, rng);
      RenderOptions o = RenderOptions::random(200 + trial * 6 + f);
      o.cast = cast;
      o.gripper = false;  // the face being read is shown whole (the gripper holds other faces)
      photos[f] = render_cube(scene, o);
    }
    const CubeFromFaces r = read_cube_faces(photos);
    if (r.reading.status != ReadingStatus::Ok) {
      ++reported;
      std::printf("%s\n", r.reading.message.c_str());
    } else if (r.reading.facelets == detail::facelet_string(scene.facelet_faces))
      ++right;
  }
  std::printf("six-photo cubes: %d of %d read right, %d reported unreadable\n", right, total,
              reported);
  EXPECT_EQ(right, total);
}

TEST(FaceReader, APhotoWithoutACubeIsAnErrorNamingTheFace) {
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
  try {
    read_face(blank, 'F');
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("face F"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bimanip::vision
