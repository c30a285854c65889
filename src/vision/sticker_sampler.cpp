#include "bimanip/vision/sticker_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/vision/image_conversion.hpp"

namespace bimanip::vision {
namespace {

using Vec3 = Eigen::Vector3d;

// Linear ramp from 0 at lo to 1 at hi.
double ramp(double x, double lo, double hi) { return std::clamp((x - lo) / (hi - lo), 0.0, 1.0); }

struct Projector {
  const effector::CameraIntrinsics& k;
  Eigen::Isometry3d T_camera_cube;
  // Pixel of a cube-frame point; nullopt behind the camera.
  [[nodiscard]] std::optional<cv::Point2d> operator()(const Vec3& p_cube) const {
    const Vec3 p = T_camera_cube * p_cube;
    if (p.z() < 1e-3) return std::nullopt;
    return cv::Point2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
  }
  [[nodiscard]] bool inside(const cv::Point2d& q) const {
    return q.x >= 0 && q.y >= 0 && q.x <= k.width - 1 && q.y <= k.height - 1;
  }
};

// Whether the segment from the camera centre to p (both in the world) passes through the box.
bool hides(const OccluderBox& box, const Vec3& camera, const Vec3& p) {
  const Eigen::Isometry3d inv = box.T_world_box.inverse();
  const Vec3 a = inv * camera, d = inv * p - a;
  double t0 = 0.0, t1 = 1.0;  // slab method on the segment a + t d
  for (int k = 0; k < 3; ++k) {
    const double h = box.half_extents[k];
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(a[k]) > h) return false;
      continue;
    }
    double lo = (-h - a[k]) / d[k], hi = (h - a[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

cv::Vec3b pixel_at(const cv::Mat& bgr, const cv::Point2d& q) {
  return bgr.at<cv::Vec3b>(cvRound(q.y), cvRound(q.x));
}
double value_of(const cv::Vec3b& px) { return std::max({px[0], px[1], px[2]}); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The sticker's inner patch: pixels sampled on an n x n grid across it, as BGR.
std::vector<cv::Vec3b> patch_pixels(const cv::Mat& bgr, const Projector& project, const Vec3& c,
                                    const FaceFrame& f, double half, int n) {
  std::vector<cv::Vec3b> px;
  px.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = half * (2.0 * (i + 0.5) / n - 1.0), b = half * (2.0 * (j + 0.5) / n - 1.0);
      if (const auto q = project(c + a * f.right + b * f.down); q && project.inside(*q))
        px.push_back(pixel_at(bgr, *q));
    }
  return px;
}

// Trimmed mean of the patch about its CIELAB median: sets rgb, lab and uniformity.
void measure_patch(const std::vector<cv::Vec3b>& px, double max_delta_e, StickerSample& s) {
  cv::Mat m(1, static_cast<int>(px.size()), CV_32FC3);
  for (std::size_t i = 0; i < px.size(); ++i)
    for (int c = 0; c < 3; ++c)
      m.at<cv::Vec3f>(0, static_cast<int>(i))[c] = static_cast<float>(px[i][2 - c] / 255.0);
  cv::Mat lab;
  cv::cvtColor(m, lab, cv::COLOR_RGB2Lab);
  std::array<double, 3> med{};
  for (int c = 0; c < 3; ++c) {
    std::vector<double> ch;
    ch.reserve(static_cast<std::size_t>(lab.cols));
    for (int i = 0; i < lab.cols; ++i) ch.push_back(lab.at<cv::Vec3f>(0, i)[c]);
    med[static_cast<std::size_t>(c)] = median(std::move(ch));
  }
  std::array<double, 3> rgb{}, l{};
  int inliers = 0;
  for (int i = 0; i < lab.cols; ++i) {
    const cv::Vec3f v = lab.at<cv::Vec3f>(0, i);
    if (std::hypot(v[0] - med[0], v[1] - med[1], v[2] - med[2]) > max_delta_e) continue;
    ++inliers;
    for (int c = 0; c < 3; ++c) {
      l[static_cast<std::size_t>(c)] += v[c];
      rgb[static_cast<std::size_t>(c)] += px[static_cast<std::size_t>(i)][2 - c];
    }
  }
  s.uniformity = static_cast<double>(inliers) / static_cast<double>(px.size());
  for (int c = 0; c < 3; ++c) {
    s.rgb[static_cast<std::size_t>(c)] = rgb[static_cast<std::size_t>(c)] / std::max(inliers, 1);
    s.lab[static_cast<std::size_t>(c)] = l[static_cast<std::size_t>(c)] / std::max(inliers, 1);
  }
}

// Brightness of the body gap around the sticker, or nullopt where no side's gap is wide enough
// in the image to be seen. Each side is probed along lines across its gap, from inside the
// sticker to past the gap (so a pose off by a few millimetres still crosses it); the darkest
// pixel on them is that side's gap (rasterized or blurred, a thin gap shows dark in some lines
// only). The result is the brightest side: a gap that something covers.
std::optional<double> gap_brightness(const cv::Mat& bgr, const Projector& project,
                                     const CubeGeometry& g, const Vec3& c, const FaceFrame& f,
                                     int row, int col, const SamplerOptions& o) {
  const double h = 0.5 * g.sticker();
  const Vec3 dirs[4] = {-f.down, f.right, f.down, -f.right};  // top, right, bottom, left
  const int neighbour_row[4] = {row - 1, row, row + 1, row};
  const int neighbour_col[4] = {col, col + 1, col, col - 1};
  std::optional<double> brightest;
  for (int side = 0; side < 4; ++side) {
    const Vec3& out = dirs[side];
    const Vec3 along = side % 2 == 0 ? f.right : f.down;
    const bool interior = neighbour_row[side] >= 0 && neighbour_row[side] <= 2 &&
                          neighbour_col[side] >= 0 && neighbour_col[side] <= 2;
    // Body between this sticker and the next (interior) or the cube's edge (rim).
    const double gap = interior ? g.pitch() - g.sticker() : 0.5 * (g.pitch() - g.sticker());
    const auto a = project(c + h * out), b = project(c + (h + gap) * out);
    if (!a || !b || cv::norm(*a - *b) < o.min_gap_px) continue;
    const double reach = interior ? h + gap + 0.4 * h : h + gap;
    std::optional<double> darkest;
    for (int k = 0; k < 7; ++k) {
      const Vec3 base = c + (0.7 * h * (k - 3) / 3.0) * along;
      const auto p0 = project(base + 0.6 * h * out), p1 = project(base + reach * out);
      if (!p0 || !p1 || !project.inside(*p0) || !project.inside(*p1)) continue;
      const int steps = std::max(2, static_cast<int>(2.0 * cv::norm(*p1 - *p0)));
      for (int s = 0; s <= steps; ++s)
        darkest = std::min(darkest.value_or(255.0),
                           value_of(pixel_at(bgr, *p0 + (*p1 - *p0) * (double(s) / steps))));
    }
    if (darkest) brightest = std::max(brightest.value_or(0.0), *darkest);
  }
  return brightest;
}

// Whether a known occluder hides any of the points (cube frame) from the camera.
bool hidden_by_occluders(const std::array<Vec3, 4>& corners, const Vec3& centre,
                         const Eigen::Isometry3d& T_world_cube, const Vec3& camera,
                         const SamplerOptions& o) {
  for (const OccluderBox& box : o.occluders) {
    if (hides(box, camera, T_world_cube * centre)) return true;
    for (const Vec3& c : corners)
      if (hides(box, camera, T_world_cube * c)) return true;
  }
  return false;
}

StickerSample sample_one(const cv::Mat& bgr, const cv::Mat& smoothed, const Projector& project,
                         const CubeGeometry& g, const Eigen::Isometry3d& T_world_cube,
                         const Vec3& camera, int index, const SamplerOptions& o) {
  StickerSample s;
  const auto face = static_cast<cube::Face>(index / 9);
  const int row = (index % 9) / 3, col = index % 3;
  const FaceFrame& f = face_frame(face);
  const Vec3 c = sticker_centre(g, face, row, col);
  const Vec3 c_cam = project.T_camera_cube * c;
  const Vec3 n_cam = project.T_camera_cube.linear() * f.normal;
  s.cos_view = -n_cam.dot(c_cam.normalized());
  if (s.cos_view <= 0) return s;  // BackFacing
  const double half = 0.5 * o.patch_fraction * g.sticker();
  const std::array<Vec3, 4> corners{
      c - half * f.right - half * f.down, c + half * f.right - half * f.down,
      c + half * f.right + half * f.down, c - half * f.right + half * f.down};
  std::array<cv::Point2d, 4> q;
  for (int k = 0; k < 4; ++k) {
    const auto p = project(corners[static_cast<std::size_t>(k)]);
    if (!p || !project.inside(*p)) {
      s.visibility = StickerVisibility::OutOfImage;
      return s;
    }
    q[static_cast<std::size_t>(k)] = *p;
  }
  s.patch_px = std::min(0.5 * (cv::norm(q[1] - q[0]) + cv::norm(q[2] - q[3])),
                        0.5 * (cv::norm(q[3] - q[0]) + cv::norm(q[2] - q[1])));
  if (s.cos_view < o.min_cos_view || s.patch_px < o.min_patch_px) {
    s.visibility = StickerVisibility::Oblique;
    return s;
  }
  if (hidden_by_occluders(corners, c, T_world_cube, camera, o)) {
    s.visibility = StickerVisibility::Occluded;
    return s;
  }
  const int n = std::clamp(static_cast<int>(std::ceil(s.patch_px)), 3, 24);
  measure_patch(patch_pixels(bgr, project, c, f, half, n), o.max_patch_delta_e, s);
  if (!smoothed.empty()) {
    // Uniformity looks for an occluder's edge, not for sensor noise: also measured on the
    // smoothed image, over the patch's inner part (smoothing brings a near sticker edge in), and
    // the better of the two counts.
    StickerSample denoised;
    measure_patch(patch_pixels(smoothed, project, c, f, 0.6 * half, n), o.max_patch_delta_e,
                  denoised);
    s.uniformity = std::max(s.uniformity, denoised.uniformity);
  }
  const std::optional<double> gap = gap_brightness(bgr, project, g, c, f, row, col, o);
  const double inside = std::max({s.rgb[0], s.rgb[1], s.rgb[2]});
  s.gap_contrast = gap ? inside / std::max(*gap, 1.0) : 0.0;
  if (s.uniformity < o.min_uniformity || (gap && s.gap_contrast < o.min_gap_contrast)) {
    s.visibility = StickerVisibility::Occluded;
    return s;
  }
  s.visibility = StickerVisibility::Seen;
  // Squarely seen, large patches count fully; grazing or tiny ones less.
  s.confidence = std::max(0.2, ramp(s.cos_view, o.min_cos_view, 0.7) *
                                   ramp(s.patch_px, o.min_patch_px, 3.0 * o.min_patch_px));
  return s;
}

std::string names_of(const std::vector<int>& facelets) {
  std::string s;
  for (int i : facelets) s += (s.empty() ? "" : " ") + cube::facelet_name(i);
  return s;
}

}  // namespace

const char* to_string(StickerVisibility v) {
  switch (v) {
    case StickerVisibility::Seen:
      return "seen";
    case StickerVisibility::BackFacing:
      return "back-facing";
    case StickerVisibility::Oblique:
      return "oblique";
    case StickerVisibility::OutOfImage:
      return "out of image";
    case StickerVisibility::Occluded:
      return "occluded";
  }
  return "?";
}

StickerSamples sample_stickers(const cv::Mat& bgr, const effector::CameraInfo& camera,
                               const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                               const SamplerOptions& o) {
  const auto& k = camera.intrinsics;
  if (bgr.type() != CV_8UC3 || bgr.cols != k.width || bgr.rows != k.height)
    throw std::invalid_argument("sample_stickers: image is " + std::to_string(bgr.cols) + "x" +
                                std::to_string(bgr.rows) + " (type " + std::to_string(bgr.type()) +
                                ") but camera '" + camera.name + "' is " + std::to_string(k.width) +
                                "x" + std::to_string(k.height) + " 8-bit BGR");
  if (!T_world_cube.matrix().allFinite() || !camera.T_world_camera.matrix().allFinite())
    throw std::invalid_argument("sample_stickers: the cube or camera '" + camera.name +
                                "' pose has a non-finite entry");
  const Projector project{k, camera.T_world_camera.inverse() * T_world_cube};
  cv::Mat smoothed;
  if (o.uniformity_smoothing_px > 0)
    cv::GaussianBlur(bgr, smoothed, cv::Size(0, 0), o.uniformity_smoothing_px);
  StickerSamples out;
  for (int i = 0; i < cube::kFacelets; ++i)
    out[static_cast<std::size_t>(i)] = sample_one(bgr, smoothed, project, geometry, T_world_cube,
                                                  camera.T_world_camera.translation(), i, o);
  return out;
}

StickerSamples sample_stickers(const effector::Image& image, const effector::CameraInfo& camera,
                               const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                               const SamplerOptions& o) {
  return sample_stickers(to_bgr(image), camera, geometry, T_world_cube, o);
}

cv::Mat draw_sticker_samples(const cv::Mat& bgr, const effector::CameraInfo& camera,
                             const CubeGeometry& geometry, const Eigen::Isometry3d& T_world_cube,
                             const StickerSamples& samples, const SamplerOptions& o) {
  cv::Mat out = bgr.clone();
  const Projector project{camera.intrinsics, camera.T_world_camera.inverse() * T_world_cube};
  const double half = 0.5 * o.patch_fraction * geometry.sticker();
  for (int i = 0; i < cube::kFacelets; ++i) {
    const StickerSample& s = samples[static_cast<std::size_t>(i)];
    if (s.visibility == StickerVisibility::BackFacing ||
        s.visibility == StickerVisibility::OutOfImage)
      continue;
    const auto face = static_cast<cube::Face>(i / 9);
    const FaceFrame& f = face_frame(face);
    const Vec3 c = sticker_centre(geometry, face, (i % 9) / 3, i % 3);
    std::vector<cv::Point> poly;
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      if (const auto q = project(c + half * (a * f.right + b * f.down)))
        poly.emplace_back(cvRound(q->x), cvRound(q->y));
    const cv::Scalar colour = s.seen() ? cv::Scalar(0, 255, 0)
                              : s.visibility == StickerVisibility::Occluded
                                  ? cv::Scalar(0, 0, 255)
                                  : cv::Scalar(0, 255, 255);
    cv::polylines(out, poly, true, colour, 1);
  }
  return out;
}

MergedColours merge_and_resolve(std::span<const StickerSamples> views, const MergeOptions& o) {
  MergedColours m;
  m.view.fill(-1);
  for (std::size_t v = 0; v < views.size(); ++v)
    for (int i = 0; i < cube::kFacelets; ++i) {
      const StickerSample& s = views[v][static_cast<std::size_t>(i)];
      const auto ui = static_cast<std::size_t>(i);
      if (s.seen() && s.confidence > m.weights[ui]) {
        m.weights[ui] = s.confidence;
        m.rgb[ui] = s.rgb;
        m.view[ui] = static_cast<int>(v);
      }
    }
  std::vector<int> centres;
  for (int i = 0; i < cube::kFacelets; ++i)
    if (m.view[static_cast<std::size_t>(i)] < 0) {
      m.unseen.push_back(i);
      if (i % 9 == 4) centres.push_back(i);
    }
  // Five centres name five colours and the sixth is the one left; two unseen leave which is which
  // open.
  if (centres.size() > 1)
    throw std::runtime_error("centre stickers never seen (they name the face colours): " +
                             names_of(centres) + "; show those faces to a camera");
  if (static_cast<int>(m.unseen.size()) > o.max_unseen)
    throw std::runtime_error(std::to_string(m.unseen.size()) + " stickers never seen in " +
                             std::to_string(views.size()) + " views: " + names_of(m.unseen));
  // Relative weights: the resolver estimates the colour noise from the reading itself.
  const double top = *std::max_element(m.weights.begin(), m.weights.end());
  StickerWeights relative = m.weights;
  for (double& w : relative) w /= top;
  m.reading = resolve_colours(m.rgb, relative, o.resolver);
  return m;
}

}  // namespace bimanip::vision
