#include "bimanip/vision/sticker_classifier.hpp"

#include <limits>
#include <opencv2/imgproc.hpp>

#include "bimanip/vision/srgb.hpp"

namespace bimanip::vision {
namespace {

constexpr double kLightnessWeight = 0.5;

// Shading scales a sticker's linear light: compare colours at equal brightness (max channel 1).
StickerRgb at_full_brightness(const StickerRgb& rgb, const std::array<double, 3>& gain) {
  std::array<double, 3> lin{};
  for (int c = 0; c < 3; ++c) lin[c] = srgb_to_linear(rgb[c]) * gain[c];
  const double top = std::max({lin[0], lin[1], lin[2], 1e-3});
  StickerRgb out{};
  for (int c = 0; c < 3; ++c) out[c] = linear_to_srgb(lin[c] / top);
  return out;
}

// sRGB (0..255) colours to CIELAB with lightness down-weighted.
std::vector<cv::Vec3d> to_lab(const std::vector<StickerRgb>& rgb) {
  if (rgb.empty()) return {};
  cv::Mat m(1, static_cast<int>(rgb.size()), CV_32FC3);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    for (int c = 0; c < 3; ++c)
      m.at<cv::Vec3f>(0, static_cast<int>(i))[c] = static_cast<float>(rgb[i][c] / 255.0);
  cv::cvtColor(m, m, cv::COLOR_RGB2Lab);
  std::vector<cv::Vec3d> lab;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const cv::Vec3f v = m.at<cv::Vec3f>(0, static_cast<int>(i));
    lab.emplace_back(kLightnessWeight * v[0], v[1], v[2]);
  }
  return lab;
}

}  // namespace

std::vector<int> classify_stickers(const std::vector<StickerRgb>& rgb,
                                   const std::vector<double>& weights, const ColourScheme& scheme) {
  std::vector<StickerRgb> ref_rgb;
  for (const StickerRgb& c : scheme.rgb) ref_rgb.push_back(at_full_brightness(c, {1.0, 1.0, 1.0}));
  const std::vector<cv::Vec3d> ref = to_lab(ref_rgb);
  std::array<double, 3> gain{1.0, 1.0, 1.0};
  std::vector<int> labels(rgb.size(), 0);
  for (int it = 0; it < 5; ++it) {
    std::vector<StickerRgb> balanced;
    for (const StickerRgb& s : rgb) balanced.push_back(at_full_brightness(s, gain));
    const std::vector<cv::Vec3d> lab = to_lab(balanced);
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < 6; ++f) {
        const cv::Vec3d d = lab[i] - ref[static_cast<std::size_t>(f)];
        if (d.dot(d) < best) best = d.dot(d), labels[i] = f;
      }
    }
    // Least-squares gains: scheme colour ~ gain * measured, per channel, in linear light.
    for (int c = 0; c < 3; ++c) {
      double num = 0, den = 0;
      for (std::size_t i = 0; i < rgb.size(); ++i) {
        const double m = srgb_to_linear(rgb[i][c]),
                     r = srgb_to_linear(scheme.rgb[static_cast<std::size_t>(labels[i])][c]);
        num += weights[i] * r * m;
        den += weights[i] * m * m;
      }
      if (den > 1e-9) gain[c] = std::clamp(num / den, 0.3, 3.0);
    }
  }
  return labels;
}

}  // namespace bimanip::vision
