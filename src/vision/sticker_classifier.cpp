#include "bimanip/vision/sticker_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "vision/cielab.hpp"
#include "vision/srgb.hpp"

namespace bimanip::vision {
namespace {

using Rgb = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoiseFloor = 0.02;   // linear light below which a channel says little (~38/255)
constexpr double kSignalFloor = 0.05;  // and below which it does not weigh in the gains (~63/255)

struct Measured {
  Rgb linear{};
  std::array<bool, 3> clipped{};
  Rgb lab{};
};

Rgb weighted_lab(const Rgb& linear, double lightness_weight) {
  Rgb lab = linear_rgb_to_lab(linear);
  lab[0] *= lightness_weight;
  return lab;
}

// The brightness that makes colour `p` (linear, gains applied) look like `m`: matched on m's
// brightest unsaturated channel, and at least enough to saturate the channels m has saturated.
double fit_brightness(const Measured& m, const Rgb& p) {
  double lower = 0, matched = 0, brightest = kNoiseFloor;
  for (int c = 0; c < 3; ++c) {
    if (m.clipped[c]) {
      lower = std::max(lower, 1.0 / std::max(p[c], 1e-4));
    } else if (m.linear[c] > brightest) {
      brightest = m.linear[c];
      matched = m.linear[c] / std::max(p[c], 1e-4);
    }
  }
  if (lower == 0 && matched == 0)  // a dark sticker: match the largest channels
    return std::max({m.linear[0], m.linear[1], m.linear[2]}) / std::max({p[0], p[1], p[2], 1e-4});
  return std::max(lower, matched);
}

double distance(const Measured& m, const Rgb& p, double brightness, double lightness_weight) {
  Rgb predicted{};
  for (int c = 0; c < 3; ++c) predicted[c] = std::min(1.0, brightness * p[c]);
  const Rgb lab = weighted_lab(predicted, lightness_weight);
  return std::hypot(lab[0] - m.lab[0], lab[1] - m.lab[1], lab[2] - m.lab[2]);
}

struct Fit {
  std::vector<StickerLabel> labels;
  std::vector<double> brightness;  // of each sticker under its label
};

// Labels every sticker given the gains and (if known) each group's brightness.
Fit label_all(const std::vector<Measured>& ms, const std::vector<int>& groups,
              const std::array<Rgb, 6>& ref, const Rgb& gain,
              const std::map<int, double>& group_brightness, const ClassifierOptions& o) {
  Fit fit;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    StickerLabel best{cube::Face::U, kInf, kInf, false};
    double best_s = 0;
    for (const cube::Face f : cube::kAllFaces) {
      Rgb p{};
      for (int c = 0; c < 3; ++c)
        p[c] = gain[c] * ref[static_cast<std::size_t>(cube::face_ordinal(f))][c];
      double s = fit_brightness(ms[i], p);
      if (const auto g = group_brightness.find(groups[i]); g != group_brightness.end())
        s = std::clamp(s, g->second / o.shading_band, g->second * o.shading_band);
      const double d = distance(ms[i], p, s, o.lightness_weight);
      if (d < best.distance) {
        best.runner_up = best.distance;
        best.distance = d;
        best.face = f;
        best_s = s;
      } else {
        best.runner_up = std::min(best.runner_up, d);
      }
    }
    best.certain = best.distance <= o.max_distance &&
                   best.runner_up >= o.min_margin * best.distance &&
                   best.runner_up >= best.distance + o.min_gap;
    fit.labels.push_back(best);
    fit.brightness.push_back(best_s);
  }
  return fit;
}

// Median brightness of each group's certain stickers.
std::map<int, double> group_medians(const Fit& fit, const std::vector<int>& groups) {
  std::map<int, std::vector<double>> all;
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (fit.labels[i].certain) all[groups[i]].push_back(fit.brightness[i]);
  std::map<int, double> out;
  for (auto& [g, v] : all) {
    auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    out[g] = *mid;
  }
  return out;
}

// Least-squares gains (measured ~ gain * brightness * scheme colour, unsaturated channels, linear
// light), normalized to a geometric mean of 1: the overall scale belongs to the brightnesses.
Rgb fit_gains(const std::vector<Measured>& ms, const std::vector<double>& weights, const Fit& fit,
              const std::array<Rgb, 6>& ref, const Rgb& previous) {
  Rgb gain = previous;
  for (int c = 0; c < 3; ++c) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      if (ms[i].clipped[c] || !fit.labels[i].certain) continue;
      const double q = fit.brightness[i] *
                       ref[static_cast<std::size_t>(cube::face_ordinal(fit.labels[i].face))][c];
      // A channel near black carries the sensor's and the paint's quirks, not the light's.
      if (q < kSignalFloor || ms[i].linear[c] < kSignalFloor) continue;
      num += weights[i] * q * ms[i].linear[c];
      den += weights[i] * q * q;
    }
    if (den > 1e-9) gain[c] = std::clamp(num / den, 0.3, 3.0);
  }
  const double mean = std::cbrt(gain[0] * gain[1] * gain[2]);
  for (double& g : gain) g /= mean;
  return gain;
}

}  // namespace

std::vector<StickerLabel> classify_stickers(const std::vector<StickerRgb>& rgb,
                                            const std::vector<double>& weights,
                                            const std::vector<int>& groups,
                                            const ColourScheme& scheme,
                                            const ClassifierOptions& o) {
  if (weights.size() != rgb.size() || groups.size() != rgb.size())
    throw std::invalid_argument("classify_stickers: " + std::to_string(rgb.size()) +
                                " colours but " + std::to_string(weights.size()) + " weights and " +
                                std::to_string(groups.size()) + " groups");
  std::vector<Measured> ms;
  for (const StickerRgb& s : rgb) {
    Measured m;
    for (int c = 0; c < 3; ++c) {
      m.linear[c] = srgb_to_linear(s[c]);
      m.clipped[c] = s[c] >= o.saturated;
    }
    m.lab = weighted_lab(m.linear, o.lightness_weight);
    ms.push_back(m);
  }
  std::array<Rgb, 6> ref{};
  for (std::size_t f = 0; f < 6; ++f)
    for (int c = 0; c < 3; ++c) ref[f][c] = srgb_to_linear(scheme.rgb[f][c]);
  Rgb gain{1.0, 1.0, 1.0};
  Fit fit = label_all(ms, groups, ref, gain, {}, o);
  for (int it = 0; it < 5; ++it) {
    gain = fit_gains(ms, weights, fit, ref, gain);
    fit = label_all(ms, groups, ref, gain, group_medians(fit, groups), o);
  }
  return fit.labels;
}

}  // namespace bimanip::vision
