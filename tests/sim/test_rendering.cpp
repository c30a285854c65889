// Headless rendering (EGL surfaceless): the global camera sees the cube's colours.
#include <gtest/gtest.h>

#include <cmath>

#include "bimanip/sim/sim_cell.hpp"
#include "cell_fixture.hpp"
#include "image_checks.hpp"

namespace bimanip::sim {
namespace {

// Pixels whose colour is near a saturated sticker colour (any brightness).
int count_pixels(const effector::Image& img, bool (*is)(int, int, int)) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    n += is(img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]);
  return n;
}
using test::green;
using test::red;

TEST(Rendering, GlobalCameraSeesTheStickersAndAUTurnShowsRedOnTheFront) {
  SimConfig config;
  config.image_width = 320;
  config.image_height = 240;
  SimCell cell(test::irp6_like_cell(), config);
  effector::CameraInfo info;
  const effector::Image before = cell.capture("global", &info);
  ASSERT_EQ(before.width, 320);
  ASSERT_EQ(before.rgb.size(), 320u * 240u * 3u);
  EXPECT_EQ(info.name, "global");
  // The cube's centre projects inside the image through the reported intrinsics and pose.
  const auto uv = test::project(info, cell.cube_truth().T_world_cube.translation());
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 160, 5);
  EXPECT_NEAR(uv->y(), 120, 5);
  const int green_before = count_pixels(before, green);  // the front face F
  EXPECT_GT(green_before, 30);
  EXPECT_LT(count_pixels(before, red), 5);  // R faces sideways, out of view
  const cube::FaceTurn u_turn[] = {{cube::Face::U, 1}};
  cell.scramble(u_turn);  // F's top row now shows R's red
  const effector::Image after = cell.capture("global");
  EXPECT_GT(count_pixels(after, red), green_before / 5);
  EXPECT_LT(count_pixels(after, green), green_before);
}

double mean(const effector::Image& img) {
  double sum = 0;
  for (auto px : img.rgb) sum += px;
  return sum / static_cast<double>(img.rgb.size());
}

TEST(Rendering, CameraNoiseAndLightingFaults) {
  SimConfig config;
  config.image_width = 160;
  config.image_height = 120;
  SimCell clean(test::irp6_like_cell(), config);
  config.faults.camera.noise_std = 8.0;
  SimCell noisy(test::irp6_like_cell(), config);
  config.faults.camera.noise_std = 0.0;
  config.faults.camera.light_scale = 0.4;
  SimCell dim(test::irp6_like_cell(), config);
  const effector::Image a = clean.capture("global"), b = noisy.capture("global"),
                        c = dim.capture("global");
  double sq = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    if (a.rgb[i] < 40 || a.rgb[i] > 215) continue;  // away from clipping
    const double d = static_cast<double>(b.rgb[i]) - a.rgb[i];
    sq += d * d;
    ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(std::sqrt(sq / n), 8.0, 1.0);
  EXPECT_LT(mean(c), 0.7 * mean(a));
}

// The video's observer cameras: `cell` sees both arms from their bases on the floor to their
// shoulders, and the cube; `closeup` sees the cube at home and at the turning site 12 cm above,
// large. Their renders draw nothing from the cameras' noise, so watching cannot change a run.
TEST(Rendering, ObserverCamerasFrameTheCellAndTheCube) {
  const robot::CellModel model = test::irp6_like_cell();
  SimConfig config;
  config.faults.camera.noise_std = 8.0;
  SimCell watched(model, config), unwatched(model, config);
  const auto info = [&](const std::string& name) {
    for (const effector::CameraInfo& c : watched.cameras())
      if (c.name == name) return c;
    ADD_FAILURE() << "no camera " << name;
    return effector::CameraInfo{};
  };
  const auto inside = [](const effector::CameraInfo& c, const Eigen::Vector3d& p) {
    const auto uv = test::project(c, p);
    return uv && uv->x() > 0 && uv->x() < c.intrinsics.width && uv->y() > 0 &&
           uv->y() < c.intrinsics.height;
  };
  const effector::CameraInfo cell = info("cell"), closeup = info("closeup");
  for (const Eigen::Isometry3d& base : model.T_world_base) {
    EXPECT_TRUE(inside(cell, base.translation())) << base.translation().transpose();
    EXPECT_TRUE(inside(cell, base * Eigen::Vector3d(0, 0, 1.41)));  // the shoulder
  }
  const Eigen::Vector3d home = model.T_world_cube_home.translation();
  EXPECT_TRUE(inside(cell, home));
  for (const double up : {0.0, 0.12}) {
    const Eigen::Vector3d c = home + Eigen::Vector3d(0, 0, up);
    ASSERT_TRUE(inside(closeup, c));
    // The cube's edge spans more than 60 px of the 480 px image (30 px in the video's inset).
    const auto a = test::project(closeup, c - Eigen::Vector3d(model.cube_size_m / 2, 0, 0));
    const auto b = test::project(closeup, c + Eigen::Vector3d(model.cube_size_m / 2, 0, 0));
    EXPECT_GT((*b - *a).norm(), 60.0);
  }
  const effector::Image frame = watched.render("cell", 320, 180);
  EXPECT_EQ(frame.width, 320);
  EXPECT_EQ(frame.rgb.size(), 320u * 180u * 3u);
  EXPECT_EQ(watched.capture("arm1_eye").rgb, unwatched.capture("arm1_eye").rgb);
  EXPECT_THROW(watched.render("cell", 1280, 720), std::invalid_argument);  // past the buffer
}

TEST(Rendering, UnknownCameraIsAnError) {
  SimCell cell(test::irp6_like_cell(), SimConfig{});
  EXPECT_THROW(cell.capture("nope"), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::sim
