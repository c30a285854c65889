// Colour resolution on real measured colours and on perturbed and synthetic cubes.
// Real data: github.com/dwalton76/rubiks-color-resolver (tests/test-data/, MIT licence,
// Copyright (c) 2019 Daniel Walton), copied to tests/data/cube-colours/ with expected answers.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bimanip/cube/random_cube.hpp"
#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/sticker_colour_file.hpp"
#include "expected_tsv.hpp"
#include "vision/facelet_faces.hpp"
#include "vision/srgb.hpp"

namespace bimanip::vision {
namespace {

const std::string kDataDir = std::string(BIMANIP_TEST_DATA_DIR) + "/cube-colours/";

std::vector<test::ExpectedCube> real_cases() {
  return test::read_expected_tsv(kDataDir + "expected.tsv");
}

// Unknown white balance and exposure (per-channel gains in linear light), a colour cast, sensor
// noise, and clipping, as a different camera under different light would give.
CubeColours perturb(const CubeColours& in, std::mt19937& rng, double gain_spread, double noise) {
  std::uniform_real_distribution<double> gain(1.0 - gain_spread, 1.0 + gain_spread);
  std::uniform_real_distribution<double> cast(-0.03, 0.03);
  std::normal_distribution<double> n(0.0, noise);
  const double exposure = gain(rng);
  const std::array<double, 3> g{exposure * gain(rng), exposure * gain(rng), exposure * gain(rng)};
  const std::array<double, 3> c{cast(rng), cast(rng), cast(rng)};
  CubeColours out = in;
  for (auto& s : out)
    for (int k = 0; k < 3; ++k)
      s[k] = std::clamp(linear_to_srgb(srgb_to_linear(s[k]) * g[k] + c[k]) + n(rng), 0.0, 255.0);
  return out;
}

TEST(ColourResolver, ReadsEveryRealMeasurementExactly) {
  const auto cases = real_cases();
  ASSERT_EQ(cases.size(), 4u);
  for (const auto& c : cases) {
    const ColourReading r = resolve_colours(load_sticker_colours(kDataDir + c.name));
    EXPECT_EQ(r.status, ReadingStatus::Ok) << c.name << ": " << r.message;
    EXPECT_EQ(r.facelets, c.facelets) << c.name;
    std::printf("%s margin %.1f mean distance %.1f\n", c.name.c_str(), r.margin, r.mean_distance);
  }
}

// The sticker means that rubiks-cube-tracker measured in its own photos (tests/data/cube-photos/,
// MIT licence, see its README.md): another camera and light than the cases above.
TEST(ColourResolver, ReadsTheTrackersMeasurementsOfRealPhotos) {
  const std::string dir = std::string(BIMANIP_TEST_DATA_DIR) + "/cube-photos/";
  const auto sets = test::read_expected_tsv(dir + "expected.tsv");
  ASSERT_EQ(sets.size(), 2u);
  for (const auto& c : sets) {
    const ColourReading r =
        resolve_colours(load_sticker_colours(dir + c.name + "/tracker-rgb.json"));
    EXPECT_EQ(r.status, ReadingStatus::Ok) << c.name << ": " << r.message;
    EXPECT_EQ(r.facelets, c.facelets) << c.name;
  }
}

// Equal weights on all stickers, corners included, read as no weights (a corner sticker's
// colour once ignored its weight while the search bound used it, and misread the cube).
TEST(ColourResolver, EqualWeightsReadAsNoWeights) {
  StickerWeights equal;
  equal.fill(0.3);
  for (const auto& c : real_cases()) {
    const CubeColours rgb = load_sticker_colours(kDataDir + c.name);
    EXPECT_EQ(resolve_colours(rgb, equal).facelets, c.facelets) << c.name;
  }
}

TEST(ColourResolver, ReadsPerturbedRealMeasurements) {
  std::mt19937 rng(7);
  int wrong = 0, ambiguous = 0, total = 0;
  for (const auto& c : real_cases()) {
    const CubeColours base = load_sticker_colours(kDataDir + c.name);
    for (int trial = 0; trial < 25; ++trial) {
      const ColourReading r = resolve_colours(perturb(base, rng, 0.25, 3.0));
      ++total;
      if (r.status == ReadingStatus::Ambiguous)
        ++ambiguous;
      else if (r.facelets != c.facelets)
        ++wrong;
    }
  }
  std::printf("perturbed real: %d cases, %d wrong, %d ambiguous\n", total, wrong, ambiguous);
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(ambiguous, total / 20);
}

// A palette with the real world's trouble: a warm white near yellow, red and orange close, a dark
// blue.
const std::array<StickerRgb, 6> kPalette{
    {{235, 232, 210}, {190, 35, 40}, {30, 150, 80}, {225, 215, 70}, {235, 100, 35}, {25, 55, 140}}};

// A scrambled cube in kPalette; per-sticker shading (lightness varies across the faces) and noise.
CubeColours synthetic_cube(std::mt19937& rng, std::string* facelets) {
  cube::CubieCube c;
  std::uniform_int_distribution<int> face(0, 5), turns(1, 3);
  for (int i = 0; i < 40; ++i)
    cube::apply_face_turn(c, static_cast<cube::Face>(face(rng)), turns(rng));
  const auto faces = detail::facelet_faces(c);
  *facelets = detail::facelet_string(faces);
  std::uniform_real_distribution<double> shade(0.7, 1.1);
  std::normal_distribution<double> noise(0.0, 4.0);
  CubeColours out{};
  for (int i = 0; i < detail::kFacelets; ++i) {
    const double s = shade(rng);
    for (int k = 0; k < 3; ++k)
      out[i][k] = std::clamp(linear_to_srgb(srgb_to_linear(kPalette[faces[i]][k]) * s) + noise(rng),
                             0.0, 255.0);
  }
  return out;
}

TEST(ColourResolver, ReadsSyntheticScrambledCubesUnderCastsAndNoise) {
  std::mt19937 rng(11);
  int wrong = 0, ambiguous = 0;
  const int total = 200;
  for (int trial = 0; trial < total; ++trial) {
    std::string expected;
    const CubeColours colours = perturb(synthetic_cube(rng, &expected), rng, 0.2, 2.0);
    const ColourReading r = resolve_colours(colours);
    if (r.status == ReadingStatus::Ambiguous)
      ++ambiguous;
    else if (r.facelets != expected)
      ++wrong;
  }
  std::printf("synthetic: %d cubes, %d wrong, %d ambiguous\n", total, wrong, ambiguous);
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(ambiguous, total / 20);
}

// The synthetic cube with each face photographed in its own light: exposure `lo`..1 (linear) and
// white balance off by up to 10 % in red and blue, on top of its per-sticker shading.
CubeColours lit_by_face(const CubeColours& in, double lo, std::mt19937& rng) {
  std::uniform_real_distribution<double> light(lo, 1.0), balance(0.9, 1.1);
  CubeColours out = in;
  for (int f = 0; f < 6; ++f) {
    const double e = light(rng);
    const std::array<double, 3> wb{balance(rng), 1.0, balance(rng)};
    for (int i = 9 * f; i < 9 * f + 9; ++i)
      for (int k = 0; k < 3; ++k)
        out[i][k] = std::clamp(linear_to_srgb(srgb_to_linear(in[i][k]) * e * wb[k]), 0.0, 255.0);
  }
  return out;
}

TEST(ColourResolver, PerFaceGainReadsFacesLitUnequally) {
  ResolverOptions flat;
  flat.per_face_gain = false;
  for (const double lo : {0.5, 0.3, 0.15}) {
    std::mt19937 rng(9);
    int wrong = 0, ambiguous = 0, flat_wrong = 0, flat_ambiguous = 0;
    const int total = 200;
    for (int trial = 0; trial < total; ++trial) {
      std::string expected;
      const CubeColours colours = lit_by_face(synthetic_cube(rng, &expected), lo, rng);
      const ColourReading r = resolve_colours(colours);
      ambiguous += r.status == ReadingStatus::Ambiguous ? 1 : 0;
      wrong += r.status == ReadingStatus::Ok && r.facelets != expected ? 1 : 0;
      const ColourReading f = resolve_colours(colours, flat);
      flat_ambiguous += f.status == ReadingStatus::Ambiguous ? 1 : 0;
      flat_wrong += f.status == ReadingStatus::Ok && f.facelets != expected ? 1 : 0;
    }
    std::printf(
        "faces lit %.2f..1: %d cubes, per-face gain %d wrong %d ambiguous; without it %d "
        "wrong %d ambiguous\n",
        lo, total, wrong, ambiguous, flat_wrong, flat_ambiguous);
    EXPECT_EQ(wrong, 0) << lo;
    EXPECT_LE(ambiguous, total / 50) << lo;
  }
}

TEST(ColourResolver, AFaceNeverSeenIsTheColourTheOthersLeave) {
  // D's nine stickers unseen (weight 0, their colours garbage): D's colour is the one the five
  // seen centres do not name, and its stickers follow from the cube's constraints, or the reading
  // says it is open. Never a wrong reading.
  std::mt19937 rng(8);
  int read = 0, open = 0, wrong = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string expected;
    CubeColours colours = synthetic_cube(rng, &expected);
    StickerWeights w;
    w.fill(1.0);
    for (int i = 27; i < 36; ++i) {
      w[i] = 0.0;
      colours[i] = {0, 0, 0};
    }
    const ColourReading r = resolve_colours(colours, w);
    if (r.status == ReadingStatus::Ambiguous)
      ++open;
    else if (r.facelets == expected)
      ++read;
    else
      ++wrong;
  }
  std::printf("D unseen: %d read, %d open, %d wrong\n", read, open, wrong);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(read, 40);
  EXPECT_GT(open, 0);  // e.g. two pairs of D edges showing one side colour each
}

TEST(ColourResolver, ASolvedCubeSeenFromAboveReadsSolved) {
  // No seen sticker has D's colour: the sixth class takes the unseen stickers only.
  std::string solved = "UUUUUUUUURRRRRRRRRFFFFFFFFFDDDDDDDDDLLLLLLLLLBBBBBBBBB";
  CubeColours colours{};
  StickerWeights w;
  w.fill(1.0);
  for (int i = 0; i < detail::kFacelets; ++i) colours[i] = kPalette[i / 9];
  for (int i = 27; i < 36; ++i) {
    w[i] = 0.0;
    colours[i] = {0, 0, 0};
  }
  const ColourReading r = resolve_colours(colours, w);
  EXPECT_EQ(r.status, ReadingStatus::Ok) << r.message;
  EXPECT_EQ(r.facelets, solved);
  w[4] = 0.0;  // U's centre unseen too: which of two colours is whose is open
  EXPECT_EQ(resolve_colours(colours, w).status, ReadingStatus::Impossible);
}

TEST(ColourResolver, ReportsAmbiguityWhenTwoColourClassesMerge) {
  // Make the two closest-coloured faces' non-centre stickers identical: only the centres differ,
  // so many readings explain the colours equally; the resolver must say so rather than guess.
  const test::ExpectedCube c = real_cases().at(0);
  CubeColours colours = load_sticker_colours(kDataDir + c.name);
  const int a = 1, b = 4;  // R and L, opposite faces
  for (int i = 0; i < detail::kFacelets; ++i) {
    const int f = c.facelets[i] == 'R' ? a : c.facelets[i] == 'L' ? b : -1;
    if (f < 0 || i % 9 == 4) continue;
    colours[i] = {128, 128, 128};
  }
  const ColourReading r = resolve_colours(colours);
  EXPECT_EQ(r.status, ReadingStatus::Ambiguous) << r.facelets;
  EXPECT_FALSE(r.runner_up.empty());
  EXPECT_NE(r.runner_up, r.facelets);
}

TEST(ColourResolver, SameCentreColoursAreImpossible) {
  CubeColours colours = load_sticker_colours(kDataDir + real_cases().at(0).name);
  colours[13] = colours[4];  // R centre painted like U's
  const ColourReading r = resolve_colours(colours);
  EXPECT_EQ(r.status, ReadingStatus::Impossible);
  EXPECT_NE(r.message.find("centres of U and R"), std::string::npos) << r.message;
}

TEST(StickerColourFile, ErrorsNameTheProblem) {
  const auto message = [](const std::string& text) {
    try {
      parse_sticker_colours(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(message("{\"1\": [1, 2, 3]}").find("square 2 is missing"), std::string::npos);
  std::string text = "{";
  for (int i = 1; i <= 54; ++i)
    text.append(1, '"')
        .append(std::to_string(i))
        .append(i == 7 ? "\": [1, 2, 300]," : "\": [1, 2, 3],");
  text.back() = '}';
  EXPECT_NE(message(text).find("square 7 value 300 is out of range"), std::string::npos);
  EXPECT_NE(message("{\"99\": [1, 2, 3]}").find("unknown square '99'"), std::string::npos);
}

TEST(FaceletTables, AgreeWithTheCubeLayer) {
  // The public cubie-to-facelet tables place stickers exactly as cube::to_facelets does.
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const cube::CubieCube c = cube::random_cube(rng);
    std::string expected(detail::kFacelets, '?');
    for (int i = 0; i < detail::kFacelets; ++i) expected[i] = "URFDLB"[i / 9];
    for (int s = 0; s < cube::kCorners; ++s)
      for (int n = 0; n < 3; ++n)
        expected[cube::facelet_tables::kCornerFacelet[s][(n + c.co[s]) % 3]] =
            cube::face_letter(cube::facelet_tables::kCornerColour[c.cp[s]][n]);
    for (int s = 0; s < cube::kEdges; ++s)
      for (int n = 0; n < 2; ++n)
        expected[cube::facelet_tables::kEdgeFacelet[s][(n + c.eo[s]) % 2]] =
            cube::face_letter(cube::facelet_tables::kEdgeColour[c.ep[s]][n]);
    ASSERT_EQ(expected, cube::to_facelets(c));
  }
}

}  // namespace
}  // namespace bimanip::vision
