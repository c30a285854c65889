// Throughput of the cube core: the validator runs on every input (the vision layer calls it on
// each reading), so its cost per call is worth knowing. Prints figures; asserts nothing.

#include <benchmark/benchmark.h>

#include <vector>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/cube/random_cube.hpp"

namespace {
using namespace bimanip::cube;

std::vector<std::string> random_facelets(int n) {
  std::mt19937_64 rng(1);
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out.push_back(to_facelets(random_cube(rng)));
  return out;
}

void BM_ParseFaceletsValid(benchmark::State& state) {
  const auto inputs = random_facelets(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(parse_facelets(inputs[i++ & 1023]));
}
BENCHMARK(BM_ParseFaceletsValid);

void BM_ParseFaceletsTwistedCorner(benchmark::State& state) {
  CubieCube c;
  c.co[0] = 1;
  const std::string twisted = to_facelets(c);
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(parse_facelets(twisted));
    } catch (const CubeError& e) {
      benchmark::DoNotOptimize(e.fault());
    }
  }
}
BENCHMARK(BM_ParseFaceletsTwistedCorner);

void BM_ToFacelets(benchmark::State& state) {
  const CubieCube c = random_cube(std::uint64_t{2});
  for (auto _ : state) benchmark::DoNotOptimize(FaceletCube(c));
}
BENCHMARK(BM_ToFacelets);

void BM_ParseMoves20(benchmark::State& state) {
  const std::string text = "R U2 F' L D B2 R' U F2 L' D2 B R2 U' F L2 D' B' Rw M2";
  for (auto _ : state) benchmark::DoNotOptimize(parse_moves(text));
}
BENCHMARK(BM_ParseMoves20);

void BM_ApplyMoves20Facelets(benchmark::State& state) {
  const auto moves = parse_moves("R U2 F' L D B2 R' U F2 L' D2 B R2 U' F L2 D' B' Rw M2");
  FaceletCube cube;
  for (auto _ : state) {
    apply_moves(cube, moves);
    benchmark::DoNotOptimize(cube);
  }
}
BENCHMARK(BM_ApplyMoves20Facelets);

void BM_RandomCube(benchmark::State& state) {
  std::mt19937_64 rng(3);
  for (auto _ : state) benchmark::DoNotOptimize(random_cube(rng));
}
BENCHMARK(BM_RandomCube);

}  // namespace

BENCHMARK_MAIN();
