// The run's colour reading (app/cube_view_reader): both arms' eye-in-hand cameras from their
// viewing poses see the five faces above the post; the face on the post comes from the cube's
// constraints, and where they leave it open the reading is refused by name, never guessed.
// Images are MuJoCo renders of the cell with the cube on its post, as the run takes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "app/cube_view_reader.hpp"
#include "bimanip/cube/cube_error.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "bimanip/robot/camera_view.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_cell.hpp"

namespace bimanip::app {
namespace {

const robot::CellModel& model() {
  static const robot::CellModel m = robot::load_cell_model(robot::default_cell_path());
  return m;
}

// Face turns that take the solved cube to `state`.
std::vector<cube::FaceTurn> scramble_to(const cube::CubieCube& state) {
  static cube::TwoPhaseSolver solver;
  cube::SolveOptions so;
  so.target_length = so.max_length;
  so.time_limit_ms = 1000;  // the first solution (well under 1 ms), even on a loaded machine
  return cube::inverse(solver.solve(state, so).turns);
}

struct Views {
  std::vector<std::pair<effector::Image, effector::CameraInfo>> shots;
  std::string truth;
};

// The cube in `state` on its post, seen by each arm's camera from its viewing pose (from below
// when `low`).
Views views_of(const cube::CubieCube& state, bool low = false, const sim::CameraFault& fault = {}) {
  sim::SimConfig config;
  config.faults.camera = fault;
  sim::SimCell cell(model(), config);
  cell.scramble(scramble_to(state));
  Views v;
  for (const effector::Arm arm : {effector::Arm::A1, effector::Arm::A2}) {
    const auto q = low ? robot::low_cube_view_joints(model(), arm)
                       : robot::default_cube_view_joints(model(), arm);
    if (!q) throw std::runtime_error("no viewing pose");
    cell.set_joint_positions(arm, *q);
  }
  for (const char* camera : {"arm1_eye", "arm2_eye"}) {
    effector::CameraInfo info;
    effector::Image image = cell.capture(camera, &info);
    v.shots.emplace_back(std::move(image), info);
  }
  v.truth = cell.cube_truth().shown_facelets;
  return v;
}

std::filesystem::path out_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("bimanip-view-reader-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

agents::CubeReading read(const Views& v, std::size_t n, const std::string& name) {
  CubeViewReader reader(vision::CubeGeometry(model().cube_size_m), out_dir(name));
  for (std::size_t i = 0; i < n; ++i) {
    const agents::VisionResult r = reader.add(v.shots[i].first, v.shots[i].second, false);
    EXPECT_TRUE(r.ok) << v.shots[i].second.name << ": " << r.detail;
  }
  return reader.read("identify");
}

TEST(CubeViewReader, BothEyesReadAScrambledCubeAndTheFaceOnThePostFollows) {
  for (const std::uint64_t seed : {3U, 11U}) {
    const Views v = views_of(cube::random_cube(seed));
    const agents::CubeReading r = read(v, 2, "two");
    ASSERT_TRUE(r.ok) << r.check << ": " << r.detail;
    EXPECT_EQ(r.facelets, v.truth);
    // Seen: everything but the D face, on the post (facelets 27..35).
    for (std::size_t i = 0; i < 54; ++i)
      EXPECT_EQ(r.seen[i] == '?', i >= 27 && i < 36) << cube::facelet_name(static_cast<int>(i));
    EXPECT_EQ(r.record["facelets_seen"], 45);
    EXPECT_EQ(r.record["views"].size(), 2U);
  }
}

TEST(CubeViewReader, OneEyeAloneLeavesFacesUnseenAndSaysWhich) {
  const Views v = views_of(cube::random_cube(3));
  const agents::CubeReading r = read(v, 1, "one");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.check, "facelets_seen");
  EXPECT_NE(r.detail.find("D5"), std::string::npos) << r.detail;
}

TEST(CubeViewReader, ACubeTheConstraintsLeaveOpenIsRefusedNotGuessed) {
  // The four D-layer edges flipped in place: each shows its D sticker on the side, so which of the
  // four hides which side colour under the cube is open (12 valid readings explain the five
  // faces seen equally well).
  cube::CubieCube flipped;
  for (const int e : {cube::DR, cube::DF, cube::DL, cube::DB}) flipped.eo[e] = 1;
  const Views v = views_of(flipped);
  const agents::CubeReading r = read(v, 2, "open");
  EXPECT_FALSE(r.ok) << r.facelets;
  EXPECT_EQ(r.check, "unambiguous") << r.detail;
  EXPECT_TRUE(r.facelets.empty());
}

TEST(CubeViewReader, TheViewsFromBelowSettleWhatTheConstraintsLeaveOpen) {
  cube::CubieCube flipped;
  for (const int e : {cube::DR, cube::DF, cube::DL, cube::DB}) flipped.eo[e] = 1;
  const Views above = views_of(flipped), below = views_of(flipped, true);
  CubeViewReader reader(vision::CubeGeometry(model().cube_size_m), out_dir("below"));
  for (const Views* v : {&above, &below})
    for (const auto& [image, camera] : v->shots)
      EXPECT_TRUE(reader.add(image, camera, false).ok) << camera.name;
  const agents::CubeReading r = reader.read("identify");
  ASSERT_TRUE(r.ok) << r.check << ": " << r.detail;
  EXPECT_EQ(r.facelets, above.truth);
  // Every D sticker but the centre, on the post, seen from one side or the other.
  EXPECT_EQ(r.record["facelets_seen"], 53);
  EXPECT_EQ(r.seen[31], '?');
}

TEST(CubeViewReader, AStageReadsOnlyItsOwnViews) {
  const Views scrambled = views_of(cube::random_cube(3)), solved = views_of(cube::CubieCube());
  CubeViewReader reader(vision::CubeGeometry(model().cube_size_m), out_dir("stages"));
  for (const auto& [image, camera] : scrambled.shots) reader.add(image, camera, false);
  ASSERT_TRUE(reader.read("identify").ok);
  for (const auto& [image, camera] : solved.shots) reader.add(image, camera, true);
  const agents::CubeReading r = reader.read("look");
  ASSERT_TRUE(r.ok) << r.detail;
  EXPECT_EQ(r.facelets, solved.truth);
  EXPECT_EQ(r.record["views"].size(), 2U);
  EXPECT_EQ(reader.record().size(), 2U);
}

TEST(CubeViewReader, NoCubeInViewIsRefusedByName) {
  CubeViewReader reader(vision::CubeGeometry(model().cube_size_m), out_dir("none"));
  effector::CameraInfo camera = views_of(cube::CubieCube()).shots[0].second;
  effector::Image black{camera.intrinsics.width, camera.intrinsics.height, {}};
  black.rgb.assign(static_cast<std::size_t>(3 * black.width * black.height), 0);
  EXPECT_FALSE(reader.add(black, camera, false).ok);
  const agents::CubeReading r = reader.read("identify");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.check, "cube_localized");
  EXPECT_EQ(r.record["views"][0]["found"], false);
}

}  // namespace
}  // namespace bimanip::app
