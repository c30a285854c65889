// Sticker sampling on MuJoCo renders of the simulated cell: four views of a scrambled cube,
// turned so the global camera sees every face, merged and resolved; occluders and bad input.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/vision/image_conversion.hpp"
#include "bimanip/vision/sticker_sampler.hpp"
#include "sim_views.hpp"

namespace bimanip::vision {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;

// Yaw by 45° (three faces in view) or 225°, upright or upside down: every face seen at least once.
Eigen::Matrix3d view_rotation(int k) {
  const double yaw = (k % 2 == 0 ? 45.0 : 225.0) * M_PI / 180.0;
  const double roll = k < 2 ? 0.0 : M_PI;
  return (AngleAxisd(yaw, Vector3d::UnitZ()) * AngleAxisd(roll, Vector3d::UnitY()))
      .toRotationMatrix();
}

// The region around the cube, samples drawn, scaled up 6x (BIMANIP_VISION_DEBUG).
void debug_crop(const test::SimView& v, const StickerSamples& s, int k, cv::Mat img = {}) {
  if (img.empty()) img = to_bgr(v.image);
  const cv::Mat all =
      draw_sticker_samples(img, v.camera, test::sim_cube(), v.truth.T_world_cube, s);
  cv::imwrite("/tmp/vis/sampler" + std::to_string(k) + ".png", test::crop_to_cube(all, v));
  cv::imwrite("/tmp/vis/raw" + std::to_string(k) + ".png", test::crop_to_cube(img, v));
  for (int i = 0; i < 54; ++i)
    if (s[i].visibility != StickerVisibility::BackFacing)
      std::printf("view %d %s %s cos %.2f px %.1f uniform %.2f gap %.2f rgb %.0f %.0f %.0f\n", k,
                  cube::facelet_name(i).c_str(), to_string(s[i].visibility), s[i].cos_view,
                  s[i].patch_px, s[i].uniformity, s[i].gap_contrast, s[i].rgb[0], s[i].rgb[1],
                  s[i].rgb[2]);
}

struct Views {
  std::vector<test::SimView> sim;
  std::vector<StickerSamples> samples;
};

const Views& four_views() {
  static const Views views = [] {
    std::mt19937_64 rng(7);
    const auto turns = test::random_turns(rng);
    Views v;
    for (int k = 0; k < 4; ++k) {
      v.sim.push_back(test::render_sim_view(test::cube_at_home(view_rotation(k)), turns));
      v.samples.push_back(sample_stickers(v.sim.back().image, v.sim.back().camera, test::sim_cube(),
                                          v.sim.back().truth.T_world_cube));
      if (getenv("BIMANIP_VISION_DEBUG")) debug_crop(v.sim.back(), v.samples.back(), k);
    }
    return v;
  }();
  return views;
}

int count(const StickerSamples& s, StickerVisibility v) {
  return static_cast<int>(
      std::count_if(s.begin(), s.end(), [v](const StickerSample& x) { return x.visibility == v; }));
}

TEST(StickerSampler, SeesThreeFacesOfTheCubeTurnedAtHome) {
  for (const StickerSamples& s : four_views().samples) {
    EXPECT_EQ(count(s, StickerVisibility::Seen), 27);
    EXPECT_EQ(count(s, StickerVisibility::BackFacing), 27);
  }
}

TEST(StickerSampler, FourViewsResolveAllFiftyFourFacelets) {
  const Views& v = four_views();
  const MergedColours m = merge_and_resolve(v.samples);
  EXPECT_TRUE(m.unseen.empty());
  EXPECT_EQ(m.reading.status, ReadingStatus::Ok) << m.reading.message;
  EXPECT_EQ(m.reading.facelets, v.sim[0].truth.shown_facelets);
}

TEST(StickerSampler, APoseOffByTwoMillimetresAndADegreeStillReadsRight) {
  const Views& v = four_views();
  std::vector<StickerSamples> samples;
  for (std::size_t k = 0; k < v.sim.size(); ++k) {
    Eigen::Isometry3d T = v.sim[k].truth.T_world_cube;
    T.translation() += Vector3d(0.0012, -0.0012, 0.0012) * (k % 2 ? 1.0 : -1.0);
    T.linear() = T.linear() * AngleAxisd(M_PI / 180, Vector3d(1, 1, 0).normalized());
    samples.push_back(sample_stickers(v.sim[k].image, v.sim[k].camera, test::sim_cube(), T));
    if (getenv("BIMANIP_VISION_DEBUG"))
      debug_crop(v.sim[k], samples.back(), 10 + static_cast<int>(k));
    EXPECT_EQ(count(samples.back(), StickerVisibility::Seen), 27) << "view " << k;
  }
  const MergedColours m = merge_and_resolve(samples);
  EXPECT_EQ(m.reading.facelets, v.sim[0].truth.shown_facelets);
}

// Paints a quadrilateral over the projection of a cube-frame rectangle on face `face`.
void paint_over(cv::Mat& bgr, const test::SimView& v, cube::Face face, double u0, double u1,
                double v0, double v1, const cv::Scalar& colour) {
  const FaceFrame& f = face_frame(face);
  const CubeGeometry& g = test::sim_cube();
  const Eigen::Isometry3d T = v.camera.T_world_camera.inverse() * v.truth.T_world_cube;
  std::vector<cv::Point> poly;
  for (const auto& [a, b] : {std::pair{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}) {
    const Vector3d p = T * (0.5 * g.edge() * f.normal + a * f.right + b * f.down);
    const auto& k = v.camera.intrinsics;
    poly.emplace_back(cvRound(k.fx * p.x() / p.z() + k.cx), cvRound(k.fy * p.y() / p.z() + k.cy));
  }
  cv::fillConvexPoly(bgr, poly, colour, cv::LINE_AA);
}

TEST(StickerSampler, APadOverHalfASticker_FarAway_MakesItOccluded) {
  const test::SimView& v = four_views().sim[0];  // U, F, L seen, stickers ~8 px
  cv::Mat bgr = to_bgr(v.image);
  const auto F = cube::Face::F;
  paint_over(bgr, v, F, -0.0095, 0.0, -0.0095, 0.0095, cv::Scalar(25, 25, 25));  // F5's left half
  const StickerSamples s = sample_stickers(bgr, v.camera, test::sim_cube(), v.truth.T_world_cube);
  if (getenv("BIMANIP_VISION_DEBUG")) debug_crop(v, s, 9, bgr);
  EXPECT_EQ(s[cube::facelet_index(F, 5)].visibility, StickerVisibility::Occluded);
  for (int i : {cube::facelet_index(F, 4), cube::facelet_index(F, 6)})
    EXPECT_TRUE(s[static_cast<std::size_t>(i)].seen());
}

// The cube 0.35 m in front of the global camera (stickers ~25 px): covers of whole stickers too.
TEST(StickerSampler, AJawOrPadCoveringStickersNearby_MakesThemOccluded) {
  const effector::CameraInfo& camera = four_views().sim[0].camera;
  Eigen::Isometry3d T = test::cube_at_home(view_rotation(0));
  T.translation() = camera.T_world_camera * Vector3d(0.0, 0.0, 0.35);
  std::mt19937_64 rng(7);
  const test::SimView v = test::render_sim_view(T, test::random_turns(rng));
  cv::Mat bgr = to_bgr(v.image);
  const auto U = cube::Face::U, F = cube::Face::F;
  // A grey jaw over U's whole back row (not quite up to the next row's gap); a black pad over
  // the whole of F5 and its gaps.
  paint_over(bgr, v, U, -0.0285, 0.0285, -0.0285, -0.012, cv::Scalar(160, 150, 150));
  paint_over(bgr, v, F, -0.012, 0.012, -0.012, 0.012, cv::Scalar(25, 25, 25));
  const StickerSamples s = sample_stickers(bgr, v.camera, test::sim_cube(), v.truth.T_world_cube);
  if (getenv("BIMANIP_VISION_DEBUG")) debug_crop(v, s, 8, bgr);
  for (int i : {0, 1, 2, cube::facelet_index(F, 5)})
    EXPECT_EQ(s[static_cast<std::size_t>(i)].visibility, StickerVisibility::Occluded)
        << cube::facelet_name(i) << ": " << to_string(s[static_cast<std::size_t>(i)].visibility);
  EXPECT_EQ(std::count_if(s.begin(), s.end(), [](const StickerSample& x) { return x.seen(); }),
            27 - 4);
}

// A jaw the image check cannot see at 1.05 m (a whole sticker row covered, gaps and all), given
// as a known box between the camera and the cube: its stickers are occluded, the others not.
TEST(StickerSampler, AKnownJawBoxHidesTheStickersBehindIt) {
  const test::SimView& v = four_views().sim[0];
  const auto U = cube::Face::U;
  const FaceFrame& f = face_frame(U);
  SamplerOptions o;
  OccluderBox jaw;  // 6 mm thick, lying 2 mm over U's back row (B at the top), 70 mm long
  jaw.half_extents = Vector3d(0.035, 0.008, 0.003);
  jaw.T_world_box = v.truth.T_world_cube;
  jaw.T_world_box.translation() =
      v.truth.T_world_cube * Vector3d(0.0335 * f.normal - 0.019 * f.down);
  o.occluders.push_back(jaw);
  const StickerSamples s =
      sample_stickers(v.image, v.camera, test::sim_cube(), v.truth.T_world_cube, o);
  for (int i : {0, 1, 2})
    EXPECT_EQ(s[static_cast<std::size_t>(i)].visibility, StickerVisibility::Occluded)
        << cube::facelet_name(i);
  EXPECT_EQ(std::count_if(s.begin(), s.end(), [](const StickerSample& x) { return x.seen(); }),
            27 - 3);
}

TEST(StickerSampler, MissingCentresAndStickersAreNamed) {
  const Views& v = four_views();
  const std::vector<StickerSamples> front(v.samples.begin(), v.samples.begin() + 1);
  try {
    merge_and_resolve(front);
    FAIL() << "one view cannot show every face";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("D5"), std::string::npos) << e.what();
  }
  std::vector<StickerSamples> samples = v.samples;
  for (StickerSamples& s : samples) s[12].visibility = StickerVisibility::Occluded;  // R4
  try {
    merge_and_resolve(samples);
    FAIL() << "R4 was never seen";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 stickers never seen in 4 views: R4"), std::string::npos)
        << e.what();
  }
  MergeOptions lenient;
  lenient.max_unseen = 1;  // R4 read from the constraints alone
  EXPECT_EQ(merge_and_resolve(samples, lenient).reading.facelets, v.sim[0].truth.shown_facelets);
}

TEST(StickerSampler, AnImageOfTheWrongSizeOrANonFinitePoseIsAnError) {
  const test::SimView& v = four_views().sim[0];
  const cv::Mat small(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(sample_stickers(small, v.camera, test::sim_cube(), v.truth.T_world_cube),
               std::invalid_argument);
  Eigen::Isometry3d bad = v.truth.T_world_cube;
  bad.translation().x() = std::nan("");
  EXPECT_THROW(sample_stickers(v.image, v.camera, test::sim_cube(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::vision
