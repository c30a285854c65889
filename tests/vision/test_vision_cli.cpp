// End-to-end checks of the vision commands through the built `bimanip` binary.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "../app/cli_runner.hpp"
#include "scenes.hpp"

namespace bimanip::test {
namespace {

const std::string kData = std::string(BIMANIP_SHARED_DATA_DIR) + "/cube-colours/";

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
  vision::CubeScene scene;
  scene.facelet_faces = vision::test::random_facelets(rng);
  scene.intrinsics = vision::test::intrinsics(640, 480, 600);
  const std::string dir = testing::TempDir() + "/read-faces";
  std::filesystem::create_directories(dir);
  std::string args;
  for (int f = 0; f < 6; ++f) {
    scene.T_camera_cube = vision::test::photo_of_face(f, 0.2, rng);
    const std::string path = dir + "/" + "URFDLB"[f] + ".png";
    cv::imwrite(path, vision::render_cube(scene, vision::RenderOptions{}));
    args += " " + path;
  }
  const CliResult r = run_cli("read-faces" + args + " --debug " + dir + "/debug");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, vision::detail::facelet_string(scene.facelet_faces) + "\n");
  EXPECT_TRUE(std::filesystem::exists(dir + "/debug/F-grid.png"));
}

}  // namespace
}  // namespace bimanip::test
