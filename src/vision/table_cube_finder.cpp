#include "bimanip/vision/table_cube_finder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

namespace bimanip::vision {
namespace {

// The pixel of a world point (nullopt behind the camera).
std::optional<cv::Point2f> project(const effector::CameraInfo& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = camera.T_world_camera.inverse() * p;
  if (c.z() <= 1e-6) return std::nullopt;
  const effector::CameraIntrinsics& k = camera.intrinsics;
  return cv::Point2f(static_cast<float>(k.fx * c.x() / c.z() + k.cx),
                     static_cast<float>(k.fy * c.y() / c.z() + k.cy));
}

// Where pixel (u, v)'s ray meets the horizontal plane at height z (nullopt: it does not, ahead).
std::optional<Eigen::Vector3d> on_plane(const effector::CameraInfo& camera, double u, double v,
                                        double z) {
  const effector::CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Vector3d d =
      camera.T_world_camera.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d o = camera.T_world_camera.translation();
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  const double t = (z - o.z()) / d.z();
  if (t <= 0) return std::nullopt;
  return o + t * d;
}

// The table top's image region, its rim `margin` in; empty if a corner is behind the camera.
cv::Mat table_mask(const effector::CameraInfo& camera, const TableTop& table, double margin,
                   cv::Size size) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  std::vector<cv::Point> corners;
  const Eigen::Vector2d h = table.half_extents_m - Eigen::Vector2d::Constant(margin);
  for (const auto& [sx, sy] : std::array<std::pair<double, double>, 4>{
           {{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}}) {
    const auto px = project(camera, table.centre + Eigen::Vector3d(sx * h.x(), sy * h.y(), 0.0));
    if (!px) return mask;
    corners.emplace_back(cvRound(px->x), cvRound(px->y));
  }
  cv::fillConvexPoly(mask, corners, cv::Scalar(255));
  return mask;
}

// The table's colour: each channel's median over its region.
cv::Vec3d table_colour(const cv::Mat& bgr, const cv::Mat& mask) {
  std::array<std::vector<std::uint8_t>, 3> channels;
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u)
      if (mask.at<std::uint8_t>(v, u) != 0)
        for (int c = 0; c < 3; ++c) channels[c].push_back(bgr.at<cv::Vec3b>(v, u)[c]);
  cv::Vec3d out;
  for (int c = 0; c < 3; ++c) {
    auto& x = channels[c];
    std::nth_element(x.begin(), x.begin() + static_cast<long>(x.size() / 2), x.end());
    out[c] = x[x.size() / 2];
  }
  return out;
}

}  // namespace

TableFinding find_cube_on_table(const cv::Mat& bgr, const effector::CameraInfo& camera,
                                const TableTop& table, const TableFinderOptions& options) {
  TableFinding f;
  const cv::Mat region = table_mask(camera, table, options.margin_m, bgr.size());
  if (cv::countNonZero(region) < 100) {
    f.failure = fmt::format("the table is not in the {} camera's view", camera.name);
    return f;
  }
  // Smoothed first: the sensor's noise (up to 8 levels) would push table pixels past a distance
  // that a white face in shade, dim light, stays within.
  cv::Mat smooth;
  cv::GaussianBlur(bgr, smooth, cv::Size(5, 5), options.blur_sigma_px);
  const cv::Vec3d colour = table_colour(smooth, region);
  cv::Mat other = cv::Mat::zeros(bgr.size(), CV_8U);
  const double d2 = options.colour_distance * options.colour_distance;
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u) {
      if (region.at<std::uint8_t>(v, u) == 0) continue;
      const cv::Vec3b& p = smooth.at<cv::Vec3b>(v, u);
      double e = 0;
      for (int c = 0; c < 3; ++c) e += (p[c] - colour[c]) * (p[c] - colour[c]);
      if (e > d2) other.at<std::uint8_t>(v, u) = 255;
    }
  // Close the gaps between stickers, drop single noisy pixels.
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::morphologyEx(other, other, cv::MORPH_CLOSE, k);
  cv::morphologyEx(other, other, cv::MORPH_OPEN, k);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(other, labels, stats, centroids, 8);
  const double z = table.centre.z() + 0.5 * options.cube_size_m;
  const Eigen::Vector2d inside =
      table.half_extents_m - Eigen::Vector2d::Constant(0.5 * options.cube_size_m);
  const effector::CameraIntrinsics& ki = camera.intrinsics;
  int largest = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    largest = std::max(largest, area);
    const double u = centroids.at<double>(i, 0), v = centroids.at<double>(i, 1);
    const auto p = on_plane(camera, u, v, z);
    if (!p) continue;
    const Eigen::Vector3d local = *p - table.centre;
    if (std::abs(local.x()) > inside.x() || std::abs(local.y()) > inside.y()) continue;
    const double depth = (camera.T_world_camera.inverse() * *p).z();
    const double side_px = options.cube_size_m * std::sqrt(ki.fx * ki.fy) / depth;
    const double expected = 1.3 * side_px * side_px;
    const double w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    if (area < options.min_area_factor * expected || area > options.max_area_factor * expected ||
        std::max(w, h) > options.max_aspect * std::min(w, h))
      continue;
    ++f.candidates;
    f.position = *p;
    f.area_px = area;
    f.expected_area_px = expected;
  }
  if (f.candidates == 1) {
    f.found = true;
    return f;
  }
  f.failure = f.candidates == 0
                  ? fmt::format(
                        "no cube on the table in the {} camera's view ({} blobs off the "
                        "table's colour, the largest {} px)",
                        camera.name, n - 1, largest)
                  : fmt::format(
                        "{} cube-sized blobs on the table in the {} camera's view: which "
                        "is the cube is not clear",
                        f.candidates, camera.name);
  return f;
}

}  // namespace bimanip::vision
