// The cube lying on the table: the config's table and start, its checks, and the seeded random
// pose of `bimanip run --cube-pose random`.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "bimanip/robot/pose.hpp"
#include "bimanip/sim/sim_config.hpp"
#include "bimanip/sim/table_pose.hpp"

namespace bimanip::sim {
namespace {

constexpr double kCube = 0.057;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TablePose, ConfigReadsTheTableAndTheCubeOnIt) {
  const SimConfig c = parse_sim_config(R"(
table: {position_m: [0.1, 0, 0.7], size_m: [1.0, 0.5, 0.04]}
cube: {on_table: true, position_m: [-0.3, 0, 0.7485], rpy_rad: [0, 0, 0.3]}
)");
  ASSERT_TRUE(c.table);
  EXPECT_EQ(c.table->name, "table");
  EXPECT_DOUBLE_EQ(c.table->half_extents_m.x(), 0.5);
  EXPECT_TRUE(c.cube.on_table);
  EXPECT_NEAR(resting_height(*c.table, kCube), 0.7485, 1e-12);
  // Without a table of its own, a cube on the table has the default one.
  const SimConfig d =
      parse_sim_config("cube: {on_table: true, position_m: [-0.4, 0, 0.7785], rpy_rad: [0, 0, 0]}");
  ASSERT_TRUE(d.table);
  EXPECT_NEAR(resting_height(*d.table, kCube), 0.7785, 1e-12);
}

TEST(TablePose, BadTableInputIsNamed) {
  EXPECT_NE(error_of([] {
              (void)parse_sim_config("cube: {on_table: true}");
            }).find("cube.on_table: needs the cube's pose"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              (void)parse_sim_config("table: {position_m: [0, 0, 1]}");
            }).find("table: needs position_m and size_m"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              (void)parse_sim_config("table: {position_m: [0, 0, 1], size_m: [1, 0, 1]}");
            }).find("table.size_m"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              (void)parse_sim_config("table: {position_m: [0, 0, 1], size: 1}");
            }).find("table.size: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              (void)parse_sim_config("cube: {on_table: maybe}");
            }).find("cube.on_table: expected true or false"),
            std::string::npos);
}

TEST(TablePose, APoseNotRestingOnTheTableIsRefusedByName) {
  const ObstacleBox t = default_table();
  const auto check = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& rpy) {
    return error_of(
        [&] { check_rests_on_table(robot::pose_from_xyz_rpy(p, rpy), t, kCube, "--cube-pose"); });
  };
  EXPECT_EQ(check({-0.4, 0.05, 0.7785}, {M_PI / 2, 0, 1.0}), "");
  EXPECT_NE(check({-0.4, 0.05, 0.80}, {0, 0, 0}).find("--cube-pose: the cube's centre is at z"),
            std::string::npos);
  EXPECT_NE(check({-0.4, 0.3, 0.7785}, {0, 0, 0}).find("off the table"), std::string::npos);
  EXPECT_NE(check({-0.4, 0.0, 0.7785}, {0.3, 0, 0}).find("does not rest on a face"),
            std::string::npos);
}

TEST(TablePose, RandomPosesRestOnTheTableInEitherArmsAreaAnyFaceDown) {
  const ObstacleBox t = default_table();
  const TableArea area;
  std::set<int> faces_down;
  int left = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Eigen::Isometry3d T = random_table_pose(seed, t, kCube);
    EXPECT_EQ(error_of([&] { check_rests_on_table(T, t, kCube, "pose"); }), "") << seed;
    const Eigen::Vector3d p = T.translation();
    EXPECT_LE(std::abs(std::abs(p.x()) - area.centre_x_m), area.half_x_m + 1e-12) << seed;
    EXPECT_LE(std::abs(p.y()), area.half_y_m + 1e-12) << seed;
    left += p.x() < 0 ? 1 : 0;
    // Which cube axis points down, and which way.
    for (int k = 0; k < 3; ++k)
      if (std::abs(T.linear().col(k).z()) > 0.99)
        faces_down.insert(2 * k + (T.linear().col(k).z() < 0 ? 0 : 1));
    EXPECT_TRUE(T.linear().isUnitary(1e-9));
  }
  EXPECT_EQ(faces_down.size(), 6U);  // every face comes down
  EXPECT_GT(left, 70);               // both areas, about evenly
  EXPECT_LT(left, 130);
  // A seed reproduces its pose; another seed gives another.
  EXPECT_TRUE(random_table_pose(9, t, kCube).isApprox(random_table_pose(9, t, kCube)));
  EXPECT_FALSE(random_table_pose(9, t, kCube).isApprox(random_table_pose(10, t, kCube), 1e-6));
}

}  // namespace
}  // namespace bimanip::sim
