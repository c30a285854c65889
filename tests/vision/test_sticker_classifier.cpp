// The sticker classifier on colours as an overexposed or tinted camera shows them.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bimanip/vision/sticker_classifier.hpp"

namespace bimanip::vision {
namespace {

struct Sticker {
  StickerRgb rgb;
  int group;
};

std::vector<StickerLabel> classify(const std::vector<Sticker>& s) {
  std::vector<StickerRgb> rgb;
  std::vector<int> groups;
  for (const Sticker& k : s) rgb.push_back(k.rgb), groups.push_back(k.group);
  return classify_stickers(rgb, std::vector<double>(s.size(), 1.0), groups, ColourScheme{});
}

// Every sticker read as the face `faces` names at its index, and sure of it.
void expect_certain_faces(const std::vector<StickerLabel>& l, const std::string& faces) {
  ASSERT_EQ(l.size(), faces.size());
  for (std::size_t i = 0; i < l.size(); ++i) {
    EXPECT_EQ(cube::face_letter(l[i].face), faces[i]) << "sticker " << i;
    EXPECT_TRUE(l[i].certain) << "sticker " << i;
  }
}

// A face lit so brightly that red saturates: its orange stickers (red clipped, green at 160) look
// yellow if judged by hue alone, while its yellow is saturated in red and green. Values from a
// MuJoCo render at 1.3x light (eye-in-hand camera).
TEST(StickerClassifier, OverexposedOrangeIsNotYellow) {
  const auto l = classify({{{254, 254, 17}, 0},
                           {{255, 255, 255}, 0},
                           {{254, 160, 0}, 0},
                           {{17, 231, 53}, 0},
                           {{254, 18, 17}, 0},
                           {{255, 160, 0}, 0},
                           {{170, 169, 170}, 1},
                           {{178, 81, 0}, 1},
                           {{151, 10, 9}, 1},
                           {{170, 150, 8}, 1}});
  expect_certain_faces(l, "DULFRLULRD");
}

// A dim face next to a bright one: the white balance is fitted on signal, not on the near-black
// channels, so dim white stays white (it read as blue when the gains followed green's blue).
TEST(StickerClassifier, DimWhiteNextToABrightFaceStaysWhite) {
  const auto l = classify({{{16, 187, 44}, 0},
                           {{255, 132, 3}, 0},
                           {{243, 14, 14}, 0},
                           {{128, 128, 129}, 1},
                           {{4, 26, 115}, 1},
                           {{134, 61, 0}, 1},
                           {{127, 114, 7}, 1}});
  expect_certain_faces(l, "FLRUBLD");
}

// A colour half-way between red and orange is not forced onto either.
TEST(StickerClassifier, HalfWayBetweenRedAndOrangeIsUncertain) {
  const auto l = classify({{{220, 60, 15}, 0}, {{0, 155, 72}, 0}, {{235, 235, 230}, 0}});
  EXPECT_FALSE(l[0].certain);
  EXPECT_TRUE(l[1].certain);
}

TEST(StickerClassifier, MismatchedLengthsAreAnError) {
  EXPECT_THROW(classify_stickers({{1, 2, 3}}, {}, {0}, ColourScheme{}), std::invalid_argument);
}

}  // namespace
}  // namespace bimanip::vision
