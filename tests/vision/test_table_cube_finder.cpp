// Localize's coarse step on MuJoCo renders of the cell: the global camera, the whole table in
// view, finds the cube lying on it (sim::random_table_pose) to about a centimetre.
#include <gtest/gtest.h>

#include <algorithm>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/sim/table_pose.hpp"
#include "bimanip/vision/image_conversion.hpp"
#include "bimanip/vision/table_cube_finder.hpp"

namespace bimanip::vision {
namespace {

TableTop top_of(const sim::ObstacleBox& t) {
  return {t.T_world_box.translation() + Eigen::Vector3d(0, 0, t.half_extents_m.z()),
          t.half_extents_m.head<2>()};
}

struct Shot {
  TableFinding found;
  Eigen::Vector3d truth;
};

Shot find_in(const sim::SimConfig& config, const robot::CellModel& model) {
  sim::SimCell cell(model, config);
  effector::CameraInfo info;
  const effector::Image image = cell.capture("global", &info);
  TableFinderOptions o;
  o.cube_size_m = model.cube_size_m;
  return {find_cube_on_table(to_bgr(image), info, top_of(*config.table), o),
          config.cube.T_world_cube ? Eigen::Vector3d(config.cube.T_world_cube->translation())
                                   : Eigen::Vector3d::Zero()};
}

sim::SimConfig on_table(std::uint64_t seed, const robot::CellModel& model) {
  sim::SimConfig c;
  c.seed = seed;
  c.table = sim::default_table();
  c.cube.on_table = true;
  c.cube.T_world_cube = sim::random_table_pose(seed, *c.table, model.cube_size_m);
  return c;
}

// Measured 2026-12-25 on seeds 1..40 (unscrambled cubes): at most 2.5 mm off (the ray of the
// blob's centroid meets the plane of the cube's centre); the issue asks for about a centimetre.
// At a colour distance of 60 a white face in shade passed for the table: 20 mm off on seed 9
// (at 30 without smoothing, 11 mm under half the light).
TEST(TableCubeFinder, FindsTheCubeAnywhereOnTheTableWithinACentimetre) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Shot s = find_in(on_table(seed, model), model);
    ASSERT_TRUE(s.found.found) << "seed " << seed << ": " << s.found.failure;
    worst = std::max(worst, (s.found.position - s.truth).norm());
    EXPECT_LT((s.found.position - s.truth).norm(), 0.01) << "seed " << seed;
  }
  RecordProperty("worst_error_mm", std::to_string(1000 * worst));
}

// At the camera fault class's bounds (`bimanip campaign`: noise up to 8 levels, light x0.5..1.3).
TEST(TableCubeFinder, FindsItThroughCameraNoiseAndDimOrBrightLight) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  for (const double light : {0.5, 1.3})
    for (std::uint64_t seed : {3, 9}) {
      sim::SimConfig c = on_table(seed, model);
      c.faults.camera.noise_std = 8;
      c.faults.camera.light_scale = light;
      const Shot s = find_in(c, model);
      ASSERT_TRUE(s.found.found) << "light " << light << ", seed " << seed << ": "
                                 << s.found.failure;
      EXPECT_LT((s.found.position - s.truth).norm(), 0.01)
          << "light " << light << ", seed " << seed;
    }
}

TEST(TableCubeFinder, AnEmptyTableIsNoCubeNamed) {
  const robot::CellModel model = robot::load_cell_model(robot::default_cell_path());
  sim::SimConfig c;
  c.table = sim::default_table();  // the cube stands on its post, above the table's middle
  const Shot s = find_in(c, model);
  EXPECT_FALSE(s.found.found);
  EXPECT_NE(s.found.failure.find("no cube on the table in the global camera's view"),
            std::string::npos)
      << s.found.failure;
}

}  // namespace
}  // namespace bimanip::vision
