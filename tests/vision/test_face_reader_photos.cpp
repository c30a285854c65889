// Reading a cube from real photos: six faces each of two cubes, taken by a Lego cube robot's
// camera in its own frame (clutter, glare, soft corners). Data: github.com/dwalton76/
// rubiks-cube-tracker (test-data/, commit 1990229, MIT licence, Copyright (c) 2019 Daniel Walton),
// copied to tests/data/cube-photos/ (see its README.md for the format).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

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

// The same photos as another camera would take them: other resolutions and framings (a 1920x1080
// frame with the cube as large as here, or small in it, or close up), turned in the image, out
// of focus, dim, JPEG-compressed, in perspective. The grid detector and the sampler must not be
// tuned to 640x480 (other sets of this kind, kept apart, include 1920x1080 photos).
struct Variant {
  const char* name;
  cv::Mat (*apply)(const cv::Mat&);
};

cv::Mat framed(const cv::Mat& in, cv::Size size) {  // centred on a grey frame
  cv::Mat out;
  const int dx = size.width - in.cols, dy = size.height - in.rows;
  cv::copyMakeBorder(in, out, dy / 2, dy - dy / 2, dx / 2, dx - dx / 2, cv::BORDER_CONSTANT,
                     cv::Scalar(90, 90, 90));
  return out;
}

cv::Mat scaled(const cv::Mat& in, cv::Size size) {
  cv::Mat out;
  cv::resize(in, out, size, 0, 0, size.width > in.cols ? cv::INTER_CUBIC : cv::INTER_AREA);
  return out;
}

const std::array<Variant, 10> kVariants{{
    {"1920x1080, cube as large",
     [](const cv::Mat& in) {
       return framed(scaled(in, {1440, 1080}), {1920, 1080});
     }},
    {"1920x1080, cube small",
     [](const cv::Mat& in) {
       return framed(in, {1920, 1080});
     }},
    {"1920x1080, close up",
     [](const cv::Mat& in) {
       return framed(scaled(in(cv::Rect(180, 90, 300, 300)), {1080, 1080}), {1920, 1080});
     }},
    {"1920x1440",
     [](const cv::Mat& in) {
       return scaled(in, {1920, 1440});
     }},
    {"320x240",
     [](const cv::Mat& in) {
       return scaled(in, {320, 240});
     }},
    {"turned 25 degrees",
     [](const cv::Mat& in) {
       cv::Mat out;
       cv::warpAffine(in, out, cv::getRotationMatrix2D(cv::Point2f(320, 240), 25, 1.0), in.size(),
                      cv::INTER_LINEAR, cv::BORDER_REFLECT);
       return out;
     }},
    {"1920x1080 out of focus (sigma 3 px)",
     [](const cv::Mat& in) {
       cv::Mat big = scaled(in, {1440, 1080});
       cv::GaussianBlur(big, big, cv::Size(0, 0), 3.0);
       return framed(big, {1920, 1080});
     }},
    {"dim (x0.55)",
     [](const cv::Mat& in) {
       cv::Mat out;
       in.convertTo(out, -1, 0.55, 0);
       return out;
     }},
    {"JPEG quality 30",
     [](const cv::Mat& in) {
       std::vector<uchar> buf;
       cv::imencode(".jpg", in, buf, {cv::IMWRITE_JPEG_QUALITY, 30});
       return cv::imdecode(buf, cv::IMREAD_COLOR);
     }},
    {"perspective",
     [](const cv::Mat& in) {
       const std::vector<cv::Point2f> a{{0, 0}, {640, 0}, {640, 480}, {0, 480}};
       const std::vector<cv::Point2f> b{{60, 30}, {600, 0}, {640, 480}, {0, 440}};
       cv::Mat out;
       cv::warpPerspective(in, out, cv::getPerspectiveTransform(a, b), in.size());
       return out;
     }},
}};

TEST(FaceReaderPhotos, ReadsTheRealPhotosAsOtherCamerasWouldTakeThem) {
  for (const auto& [set, expected] : test::read_expected_tsv(kPhotoDir + "expected.tsv"))
    for (const Variant& v : kVariants) {
      std::array<cv::Mat, 6> photos = load_photos(set);
      for (cv::Mat& p : photos) p = v.apply(p);
      const CubeFromFaces r = read_cube_faces(photos);
      EXPECT_EQ(r.reading.status, ReadingStatus::Ok) << set << ", " << v.name;
      EXPECT_EQ(r.reading.facelets, expected)
          << set << ", " << v.name << differences(r.reading.facelets, expected);
    }
}

}  // namespace
}  // namespace bimanip::vision
