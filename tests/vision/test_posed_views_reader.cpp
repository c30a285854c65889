// All 54 colours from arm1's eye-in-hand camera: a scrambled cube at its handling pose, turned
// four ways (as a second arm would present it), each view localized, then sampled at the pose
// Localize found and resolved together; and the failure when a face is never shown.

#include <gtest/gtest.h>

#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/image_conversion.hpp"
#include "bimanip/vision/posed_views_reader.hpp"
#include "sim_views.hpp"

namespace bimanip::vision {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;

// The run's viewing direction sees the cube's -x, -y and +z faces at home; these turns show
// (L F U), (R B U), (L B D), (R F D): every face twice.
Eigen::Matrix3d presented(int k) {
  const std::array<Vector3d, 4> axes{Vector3d::UnitZ(), Vector3d::UnitZ(), Vector3d::UnitX(),
                                     Vector3d::UnitY()};
  return AngleAxisd(k == 0 ? 0.0 : M_PI, axes[static_cast<std::size_t>(k)]).toRotationMatrix();
}

struct Shots {
  std::vector<PosedView> views;
  std::string truth;
};

// Each view's cube pose is Localize's, not the simulator's.
const Shots& shots() {
  static const Shots s = [] {
    std::mt19937_64 rng(11);
    const auto turns = test::random_turns(rng);
    Shots out;
    for (int k = 0; k < 4; ++k) {
      const sim::CameraFault fault{};
      const test::SimView v =
          test::render_sim_view(test::cube_at_home(presented(k)), turns, fault, 1, true);
      const CubePose p = localize_cube(to_bgr(v.image), v.camera, test::sim_cube());
      if (!p.found) throw std::runtime_error("view " + std::to_string(k) + ": " + p.failure);
      out.views.push_back({v.image, v.camera, p.T_world_cube, {}});
      out.truth = v.truth.shown_facelets;
    }
    return out;
  }();
  return s;
}

TEST(PosedViewsReader, FourEyeInHandViewsReadAll54) {
  const MergedColours m = read_posed_views(shots().views, test::sim_cube());
  EXPECT_EQ(m.reading.status, ReadingStatus::Ok);
  EXPECT_EQ(m.reading.facelets, shots().truth);
  EXPECT_TRUE(m.unseen.empty());
  for (int i = 0; i < 54; ++i) EXPECT_GE(m.view[static_cast<std::size_t>(i)], 0) << i;
}

TEST(PosedViewsReader, AFaceNeverShownIsNamed) {
  // The first two views show U, R, F, L, B but never D.
  const std::span<const PosedView> two(shots().views.data(), 2);
  try {
    read_posed_views(two, test::sim_cube());
    FAIL() << "read 54 colours without seeing D";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("D5"), std::string::npos) << what;
    EXPECT_EQ(what.find("U5"), std::string::npos) << what;
  }
}

TEST(PosedViewsReader, NoViewsOrAWrongSizedImageIsAnError) {
  EXPECT_THROW(read_posed_views({}, test::sim_cube()), std::invalid_argument);
  std::vector<PosedView> bad{shots().views[0]};
  bad[0].image.width /= 2;
  EXPECT_THROW(read_posed_views(bad, test::sim_cube()), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::vision
