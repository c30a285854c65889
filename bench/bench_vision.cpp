// Vision timings on one core: colour resolution of the real measurements, and Localize and grid
// detection on rendered 640x480 scenes (the test renderer's and the MuJoCo cell's, eye-in-hand and
// global camera). Prints figures; asserts nothing.

#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/sticker_colour_file.hpp"
#include "bimanip/vision/sticker_sampler.hpp"
#include "vision/scenes.hpp"
#include "vision/sim_localize_trials.hpp"

namespace {

using namespace bimanip::vision;

const char* const kColourFiles[] = {"3x3x3-solved-01.txt", "3x3x3-checkerboard.txt",
                                    "3x3x3-random-01.txt", "3x3x3-random-02.txt"};

void BM_ResolveColours(benchmark::State& state) {
  const CubeColours colours = load_sticker_colours(std::string(BIMANIP_TEST_DATA_DIR) +
                                                   "/cube-colours/" + kColourFiles[state.range(0)]);
  state.SetLabel(kColourFiles[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(resolve_colours(colours));
}
BENCHMARK(BM_ResolveColours)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

struct Scenes {
  std::vector<cv::Mat> images;
  std::vector<bimanip::effector::CameraInfo> cameras;
  std::vector<Eigen::Isometry3d> cubes;  // T_world_cube
  Scenes() {
    std::mt19937_64 rng(99);
    for (int i = 0; i < 20; ++i) {
      const auto s = test::random_localize_scene(rng);
      images.push_back(
          render_cube(s.scene, RenderOptions::random(500 + static_cast<std::uint64_t>(i))));
      cameras.push_back(s.camera);
      cubes.push_back(s.T_world_cube);
    }
  }
};
const Scenes& scenes() {
  static const Scenes s;
  return s;
}

void BM_Localize640x480(benchmark::State& state) {
  const Scenes& s = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(localize_cube(s.images[i], s.cameras[i], test::kTestCube));
    i = (i + 1) % s.images.size();
  }
}
BENCHMARK(BM_Localize640x480)->Unit(benchmark::kMillisecond);

// 20 seeded MuJoCo renders of the acceptance run's poses; range 1: eye-in-hand, 0: global camera.
struct SimScenes {
  std::vector<cv::Mat> images;
  std::vector<bimanip::effector::CameraInfo> cameras;
  explicit SimScenes(bool eye_in_hand) {
    for (std::uint64_t i = 0; i < 20; ++i) {
      const test::SimView v = test::random_sim_view(2026 * 100000 + i, eye_in_hand);
      images.push_back(to_bgr(v.image));
      cameras.push_back(v.camera);
    }
  }
};

void BM_LocalizeMuJoCo640x480(benchmark::State& state) {
  static const SimScenes global(false), eye(true);
  const SimScenes& s = state.range(0) == 1 ? eye : global;
  state.SetLabel(state.range(0) == 1 ? "eye-in-hand" : "global");
  std::size_t i = 0;
  int found = 0, runs = 0;
  for (auto _ : state) {
    found += localize_cube(s.images[i], s.cameras[i], test::sim_cube()).found ? 1 : 0;
    ++runs;
    i = (i + 1) % s.images.size();
  }
  state.counters["found_fraction"] = static_cast<double>(found) / std::max(runs, 1);
}
BENCHMARK(BM_LocalizeMuJoCo640x480)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_DetectGrids640x480(benchmark::State& state) {
  const Scenes& s = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detect_face_grids(s.images[i]));
    i = (i + 1) % s.images.size();
  }
}
BENCHMARK(BM_DetectGrids640x480)->Unit(benchmark::kMillisecond);

void BM_SampleStickers640x480(benchmark::State& state) {
  const Scenes& s = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        sample_stickers(s.images[i], s.cameras[i], test::kTestCube, s.cubes[i]));
    i = (i + 1) % s.images.size();
  }
}
BENCHMARK(BM_SampleStickers640x480)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
