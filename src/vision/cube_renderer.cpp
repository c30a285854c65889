#include "bimanip/vision/cube_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vision/srgb.hpp"

namespace bimanip::vision {
namespace {

constexpr int kShift = 6;  // sub-pixel bits for fillConvexPoly
constexpr double kScale = 1 << kShift;

cv::Scalar shaded_bgr(const StickerRgb& rgb, double light, const std::array<double, 3>& cast) {
  return {linear_to_srgb(srgb_to_linear(rgb[2]) * light * cast[2]),
          linear_to_srgb(srgb_to_linear(rgb[1]) * light * cast[1]),
          linear_to_srgb(srgb_to_linear(rgb[0]) * light * cast[0])};
}

cv::Point2d project(const effector::CameraIntrinsics& k, const Eigen::Vector3d& p) {
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

// Polygons are filled without anti-aliasing (fast); small images are supersampled instead.
void fill(cv::Mat& img, const std::vector<cv::Point2d>& poly, const cv::Scalar& colour) {
  std::vector<cv::Point> fixed;
  for (const auto& p : poly)
    fixed.emplace_back(cvRound(p.x * kScale), cvRound(p.y * kScale));  // pixel centres at integers
  cv::fillConvexPoly(img, fixed, colour, cv::LINE_8, kShift);
}

void draw_clutter(cv::Mat& img, std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const cv::Point2d c(u(rng) * img.cols, u(rng) * img.rows);
    const double r = (0.03 + 0.1 * u(rng)) * img.rows;
    const int sides = 3 + static_cast<int>(u(rng) * 3);
    const double phase = u(rng) * CV_2PI;
    std::vector<cv::Point2d> poly;
    for (int s = 0; s < sides; ++s)
      poly.emplace_back(c.x + r * std::cos(phase + s * CV_2PI / sides),
                        c.y + r * std::sin(phase + s * CV_2PI / sides));
    fill(img, poly, cv::Scalar(255 * u(rng), 255 * u(rng), 255 * u(rng)));
  }
}

// A grey finger from outside the cube's image toward a point on it, covering part of the cube.
void draw_gripper(cv::Mat& img, std::mt19937_64& rng, const std::vector<cv::Point2d>& cube_pts) {
  cv::Point2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : cube_pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const cv::Point2d size = hi - lo;
  const double angle = u(rng) * CV_2PI;
  const cv::Point2d dir(std::cos(angle), std::sin(angle));
  const cv::Point2d centre = 0.5 * (lo + hi);
  // The fingertip reaches 25-40 % of the way into the cube's box from its rim.
  const double extent = 0.5 * std::max(size.x, size.y);
  const cv::Point2d tip = centre + dir * extent * (0.6 + 0.15 * u(rng));
  const cv::Point2d base = centre + dir * 4.0 * extent;
  const cv::Point2d side(-dir.y, dir.x);
  const double w = extent * (0.25 + 0.2 * u(rng));
  const double grey = 90 + 100 * u(rng);
  fill(img, {tip + side * w, tip - side * w, base - side * w * 1.3, base + side * w * 1.3},
       cv::Scalar(grey, grey, grey + 10));
}

}  // namespace

RenderOptions RenderOptions::random(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RenderOptions o;
  o.seed = seed;
  o.ambient = 0.25 + 0.3 * u(rng);
  o.diffuse = 0.4 + 0.5 * u(rng);
  o.light_from_camera = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.8, -0.5 - u(rng)).normalized();
  for (double& c : o.cast) c = 0.8 + 0.4 * u(rng);
  o.noise_sigma = 4.0 * u(rng);
  o.blur_sigma = 1.0 * u(rng);
  o.clutter = static_cast<int>(12 * u(rng));
  o.gripper = u(rng) < 0.35;
  o.glare = u(rng) < 0.3;
  return o;
}

std::vector<cube::Face> visible_faces(const Eigen::Isometry3d& T_camera_cube, const CubeGeometry& g,
                                      double min_cos) {
  std::vector<cube::Face> faces;
  for (const cube::Face f : cube::kAllFaces) {
    const Eigen::Vector3d n = T_camera_cube.linear() * face_frame(f).normal;
    const Eigen::Vector3d c = T_camera_cube * (0.5 * g.edge() * face_frame(f).normal);
    if (-n.dot(c.normalized()) > min_cos) faces.push_back(f);
  }
  return faces;
}

cv::Mat render_cube(const CubeScene& scene, const RenderOptions& o) {
  // Supersample small images 3x: edges then carry the sub-pixel coverage a real sensor integrates.
  const int ss = scene.intrinsics.width * scene.intrinsics.height <= 800 * 600 ? 3 : 1;
  effector::CameraIntrinsics k = scene.intrinsics;
  k.width *= ss;
  k.height *= ss;
  k.fx *= ss;
  k.fy *= ss;
  k.cx = k.cx * ss + 0.5 * (ss - 1);
  k.cy = k.cy * ss + 0.5 * (ss - 1);
  const CubeGeometry& g = scene.geometry;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  cv::Mat img(k.height, k.width, CV_8UC3);
  // A table-like background with a gentle gradient.
  const cv::Scalar top(60 + 120 * u(rng), 60 + 120 * u(rng), 60 + 120 * u(rng));
  for (int y = 0; y < img.rows; ++y) img.row(y).setTo(top * (0.7 + 0.3 * y / img.rows));
  draw_clutter(img, rng, o.clutter);

  const Eigen::Vector3d light = o.light_from_camera.normalized();
  std::vector<cv::Point2d> cube_pts;
  for (const cube::Face f : visible_faces(scene.T_camera_cube, g)) {
    const FaceFrame& ff = face_frame(f);
    const Eigen::Vector3d n = scene.T_camera_cube.linear() * ff.normal;
    const double shade = o.ambient + o.diffuse * std::max(0.0, n.dot(light));
    std::vector<cv::Point2d> body;
    const double h = 0.5 * g.edge();
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      body.push_back(
          project(k, scene.T_camera_cube * (h * ff.normal + a * h * ff.right + b * h * ff.down)));
    cube_pts.insert(cube_pts.end(), body.begin(), body.end());
    fill(img, body, shaded_bgr({22, 22, 24}, shade, o.cast));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        std::vector<cv::Point2d> poly;
        for (const auto& p : sticker_corners(g, f, r, c))
          poly.push_back(project(k, scene.T_camera_cube * p));
        const int colour =
            scene.facelet_faces[static_cast<std::size_t>(cube::face_ordinal(f) * 9 + r * 3 + c)];
        fill(img, poly,
             shaded_bgr(scene.scheme.rgb[static_cast<std::size_t>(colour)], shade, o.cast));
      }
    if (o.glare && u(rng) < 0.5) {
      const auto spot =
          project(k, scene.T_camera_cube * sticker_centre(g, f, static_cast<int>(u(rng) * 3),
                                                          static_cast<int>(u(rng) * 3)));
      const double r =
          0.15 * g.sticker() * k.fx / (scene.T_camera_cube * Eigen::Vector3d::Zero()).z();
      const cv::RotatedRect box(cv::Point2f(spot), cv::Size2f(float(2 * r), float(1.2 * r)),
                                float(360 * u(rng)));
      cv::ellipse(img, box, cv::Scalar(250, 250, 250), cv::FILLED, cv::LINE_8);
    }
  }
  if (o.gripper && !cube_pts.empty()) draw_gripper(img, rng, cube_pts);
  if (ss > 1)
    cv::resize(img, img, cv::Size(scene.intrinsics.width, scene.intrinsics.height), 0, 0,
               cv::INTER_AREA);
  if (o.blur_sigma > 0.05) cv::GaussianBlur(img, img, cv::Size(), o.blur_sigma);
  if (o.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_16SC3);
    cv::RNG noise_rng(o.seed + 1);
    noise_rng.fill(noise, cv::RNG::NORMAL, 0, o.noise_sigma);
    cv::add(img, noise, img, cv::noArray(), CV_8U);
  }
  return img;
}

}  // namespace bimanip::vision
