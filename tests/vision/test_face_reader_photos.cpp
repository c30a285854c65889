// Reading a cube from real photos: six faces each of two cubes, taken by a Lego cube robot's
// camera in its own frame (clutter, glare, soft corners). Data: github.com/dwalton76/
// rubiks-cube-tracker (test-data/, commit 1990229, MIT licence, Copyright (c) 2019 Daniel Walton),
// copied to tests/data/cube-photos/ (see its README.md for the format).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "bimanip/vision/face_reader.hpp"
#include "expected_tsv.hpp"

namespace bimanip::vision {
namespace {

const std::string kPhotoDir = std::string(BIMANIP_TEST_DATA_DIR) + "/cube-photos/";

std::array<cv::Mat, 6> load_photos(const std::string& set) {
  std::array<cv::Mat, 6> photos;
  for (int f = 0; f < 6; ++f)
    photos[f] = cv::imread(kPhotoDir + set + "/rubiks-side-" + "URFDLB"[f] + ".png");
  return photos;
}

// The misread facelets, as "<face><index 1..9>:<read>/<expected>", for a failure message.
std::string differences(const std::string& read, const std::string& expected) {
  std::string out;
  for (std::size_t i = 0; i < std::min(read.size(), expected.size()); ++i)
    if (read[i] != expected[i])
      out += std::string(" ") + "URFDLB"[i / 9] + std::to_string(i % 9 + 1) + ":" + read[i] + "/" +
             expected[i];
  return out;
}

TEST(FaceReaderPhotos, ReadsBothRealPhotoSetsExactly) {
  const auto sets = test::read_expected_tsv(kPhotoDir + "expected.tsv");
  ASSERT_EQ(sets.size(), 2u) << "tests/data/cube-photos/expected.tsv missing or changed";
  for (const auto& [set, expected] : sets) {
    const std::array<cv::Mat, 6> photos = load_photos(set);
    for (const cv::Mat& p : photos) ASSERT_EQ(p.size(), cv::Size(640, 480)) << set;
    const CubeFromFaces r = read_cube_faces(photos);
    EXPECT_EQ(r.reading.status, ReadingStatus::Ok) << set << ": " << r.reading.message;
    EXPECT_EQ(r.reading.facelets, expected) << set << differences(r.reading.facelets, expected);
    for (int f = 0; f < 6; ++f) {
      // The robot holds the face in the middle of its view: a grid elsewhere would be clutter.
      // Every sticker's outline is found: none is placed by the homography alone.
      const FaceGrid& g = r.grids[f];
      const std::string where = set + " face " + "URFDLB"[f];
      EXPECT_EQ(g.detected_count(), 9) << where;
      EXPECT_LT(std::abs(g.centres[4].x - 320), 160) << where;
      EXPECT_LT(std::abs(g.centres[4].y - 240), 120) << where;
    }
    std::printf("%s margin %.1f mean distance %.1f\n", set.c_str(), r.reading.margin,
                r.reading.mean_distance);
  }
}

}  // namespace
}  // namespace bimanip::vision
