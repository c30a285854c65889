// End-to-end checks of the vision commands through the built `bimanip` binary.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "../app/cli_runner.hpp"
#include "expected_tsv.hpp"
#include "scenes.hpp"

namespace bimanip::test {
namespace {

// Real measured colours: github.com/dwalton76/rubiks-color-resolver (MIT licence), see
// tests/data/cube-colours/README.md.
const std::string kData = std::string(BIMANIP_TEST_DATA_DIR) + "/cube-colours/";

TEST(ReadColoursCli, PrintsTheFaceletString) {
  const CliResult r = run_cli("read-colours " + kData + "3x3x3-random-02.txt");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "BBRLULRBFDDUURFBULDULRFRUDRFBDFDLUFBUFFRLDRDLFLLRBBDUB\n");
}

TEST(ReadColoursCli, BadInputIsAnErrorNamingIt) {
  const std::string path = testing::TempDir() + "/missing-square.json";
  std::ofstream(path) << R"({"1": [1, 2, 3]})";
  const CliResult r = run_cli("read-colours " + path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("square 2 is missing"), std::string::npos) << r.out;
}

TEST(ReadColoursCli, ImpossibleReadingExitsNonZero) {
  std::string text = "{";
  for (int i = 1; i <= 54; ++i)
    text.append(1, '"').append(std::to_string(i)).append("\": [10, 200, 30],");
  text.back() = '}';
  const std::string path = testing::TempDir() + "/all-green.json";
  std::ofstream(path) << text;
  const CliResult r = run_cli("read-colours " + path);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("impossible"), std::string::npos) << r.out;
}

TEST(ReadFacesCli, ReadsSixRenderedPhotosAndWritesTheGrids) {
  std::mt19937_64 rng(21);
  vision::CubeScene scene{.geometry = vision::test::kTestCube};
  scene.facelet_faces = vision::test::random_facelets(rng);
  scene.intrinsics = vision::test::intrinsics(640, 480, 600);
  const std::string dir = testing::TempDir() + "/read-faces";
  std::filesystem::create_directories(dir);
  std::string args;
  for (const cube::Face f : cube::kAllFaces) {
    scene.T_camera_cube = vision::test::photo_of_face(f, 0.2, rng);
    const std::string path = dir + "/" + cube::face_letter(f) + ".png";
    cv::imwrite(path, vision::render_cube(scene, vision::RenderOptions{}));
    args += " " + path;
  }
  const CliResult r = run_cli("read-faces" + args + " --debug " + dir + "/debug");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, vision::detail::facelet_string(scene.facelet_faces) + "\n");
  EXPECT_TRUE(std::filesystem::exists(dir + "/debug/F-grid.png"));
  // Each face's grid is drawn over its photo: the photo's size, not the photo unchanged.
  for (const char face : std::string("URFDLB")) {
    const cv::Mat photo = cv::imread(dir + "/" + face + ".png");
    const cv::Mat grid = cv::imread(dir + "/debug/" + face + "-grid.png");
    ASSERT_EQ(grid.size(), photo.size()) << face;
    ASSERT_EQ(grid.type(), photo.type()) << face;
    EXPECT_GT(cv::norm(grid, photo, cv::NORM_L1), 0.0) << face;
  }
}

// Real photos from a cube robot's camera: github.com/dwalton76/rubiks-cube-tracker (MIT licence),
// see tests/data/cube-photos/README.md.
TEST(ReadFacesCli, ReadsBothRealPhotoSetsExactly) {
  const std::string dir = std::string(BIMANIP_TEST_DATA_DIR) + "/cube-photos/";
  const auto sets = vision::test::read_expected_tsv(dir + "expected.tsv");
  ASSERT_EQ(sets.size(), 2u);
  for (const auto& [set, expected] : sets) {
    std::string args;
    for (const char face : std::string("URFDLB"))
      args += " " + dir + set + "/rubiks-side-" + face + ".png";
    const CliResult r = run_cli("read-faces" + args);
    EXPECT_EQ(r.exit_code, 0) << set << ": " << r.out;
    EXPECT_EQ(r.out, expected + "\n") << set;
  }
}

std::string camera_yaml(const effector::CameraInfo& c) {
  const Eigen::Quaterniond q(c.T_world_camera.linear());
  const Eigen::Vector3d t = c.T_world_camera.translation();
  std::ostringstream y;
  y.precision(17);
  y << "name: global\nintrinsics: {width: " << c.intrinsics.width
    << ", height: " << c.intrinsics.height << ", fx: " << c.intrinsics.fx
    << ", fy: " << c.intrinsics.fy << ", cx: " << c.intrinsics.cx << ", cy: " << c.intrinsics.cy
    << "}\nT_world_camera:\n  translation: [" << t.x() << ", " << t.y() << ", " << t.z()
    << "]\n  quaternion: [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]\n";
  return y.str();
}

TEST(LocalizeCli, PrintsThePoseAsJson) {
  std::mt19937_64 rng(8);
  vision::test::LocalizeScene s = vision::test::random_localize_scene(rng);
  const std::string dir = testing::TempDir();
  cv::imwrite(dir + "/scene.png", vision::render_cube(s.scene, vision::RenderOptions{}));
  std::ofstream(dir + "/camera.yaml") << camera_yaml(s.camera);
  const CliResult r = run_cli("localize " + dir + "/scene.png --camera " + dir + "/camera.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["found"].get<bool>());
  const Eigen::Vector3d p(j["position"][0], j["position"][1], j["position"][2]);
  EXPECT_LT((p - s.T_world_cube.translation()).norm(), 0.002) << r.out;
  const auto& q = j["quaternion_wxyz"];
  const Eigen::Quaterniond qe(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                              q[3].get<double>());
  EXPECT_LT(qe.angularDistance(Eigen::Quaterniond(s.T_world_cube.linear())), 1.0 * M_PI / 180)
      << r.out;
  EXPECT_GE(j["faces_seen"].size(), 2u);
}

// A 70 mm cube: found right with a cell whose cube.size says so, placed wrong (its distance scaled
// by 57/70) or not found with the default cell's 57 mm.
TEST(LocalizeCli, TakesTheCubeSizeFromTheCell) {
  std::mt19937_64 rng(8);
  vision::test::LocalizeScene s = vision::test::random_localize_scene(rng);
  s.scene.geometry = vision::CubeGeometry(0.07);
  const std::string dir = testing::TempDir() + "/cube70";
  std::filesystem::create_directories(dir);
  cv::imwrite(dir + "/scene.png", vision::render_cube(s.scene, vision::RenderOptions{}));
  std::ofstream(dir + "/camera.yaml") << camera_yaml(s.camera);
  std::ifstream in(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml");
  std::string cell((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string size = "size: 0.057";
  ASSERT_NE(cell.find(size), std::string::npos);
  std::ofstream(dir + "/cell.yaml") << cell.replace(cell.find(size), size.size(), "size: 0.07");
  const auto position_error = [&](const std::string& options) {
    const CliResult r =
        run_cli("localize " + dir + "/scene.png --camera " + dir + "/camera.yaml" + options);
    // The JSON on stdout; a failure's "error: ..." line on stderr may come before or after it.
    const std::size_t begin = r.out.find('{'), end = r.out.rfind('}');
    if (begin == std::string::npos || end == std::string::npos) {
      ADD_FAILURE() << options << ": no JSON\n" << r.out;
      return HUGE_VAL;
    }
    const auto j = nlohmann::json::parse(r.out.substr(begin, end - begin + 1));
    if (!j["found"].get<bool>()) return HUGE_VAL;
    const Eigen::Vector3d p(j["position"][0], j["position"][1], j["position"][2]);
    return (p - s.T_world_cube.translation()).norm();
  };
  EXPECT_LT(position_error(" --cell " + dir + "/cell.yaml"), 0.002);
  EXPECT_GT(position_error(""), 0.05);
}

TEST(LocalizeCli, CameraFileErrorsNameTheKey) {
  const std::string path = testing::TempDir() + "/bad-camera.yaml";
  std::ofstream(path) << "intrinsics: {width: 640, height: 480, fx: 600, fy: 600, cx: 320}\n";
  const CliResult r = run_cli("localize " + path + " --camera " + path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("'intrinsics.cy' is missing"), std::string::npos) << r.out;
}

TEST(LocalizeCli, NoCubeIsAFailureWithNonZeroExit) {
  const std::string dir = testing::TempDir();
  cv::imwrite(dir + "/empty.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(50, 100, 150)));
  effector::CameraInfo c;
  c.intrinsics = vision::test::intrinsics(640, 480, 600);
  std::ofstream(dir + "/camera2.yaml") << camera_yaml(c);
  const CliResult r = run_cli("localize " + dir + "/empty.png --camera " + dir + "/camera2.yaml");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("no cube found"), std::string::npos) << r.out;
}

TEST(BenchVisionCli, PrintsFiguresAsJson) {
  const CliResult r = run_cli("bench vision --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["resolve_colours_cpu_ms"].get<double>(), 0.0);
  EXPECT_GT(j["localize_640x480_cpu_ms"].get<double>(), 0.0);
  EXPECT_TRUE(j["localize_found"].get<bool>());
  // Each figure on both clocks, and nothing else.
  EXPECT_EQ(j.size(), 11u) << r.out;
  for (const char* figure : {"resolve_colours", "localize_640x480", "sample_stickers_640x480",
                             "resolve_colours_flat", "view_read_640x480"})
    for (const char* clock : {"_cpu_ms", "_wall_ms"}) {
      const std::string key = std::string(figure) + clock;
      ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << "\n" << r.out;
      const double ms = j[key];
      EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << key << " " << ms;
    }
}

}  // namespace
}  // namespace bimanip::test
