#include "bimanip/vision/cube_localizer.hpp"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <tuple>

#include "bimanip/vision/sticker_classifier.hpp"

namespace bimanip::vision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct IdentifiedGrid {
  FaceGrid grid;  // as detected
  cube::Face face = cube::Face::U;
  std::array<cube::Face, 9> labels{};
  std::array<bool, 9> certain{};  // the colour is clearly that label's (else not read)
};

struct Hypothesis {
  cv::Vec3d rvec, tvec;
  double rms = kInf;
  std::vector<int> turns;
  std::vector<cv::Point3d> obj;  // the sticker centres the final fit used
  std::vector<cv::Point2d> img;  // per grid: the rotation that maps it onto its face's net lattice
};

cv::Point3d cv_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Object and image points of one grid's detected stickers, with the grid turned `turn` times.
void add_points(const IdentifiedGrid& g, int turn, const CubeGeometry& geo,
                std::vector<cv::Point3d>& obj, std::vector<cv::Point2d>& img) {
  const FaceGrid t = rotate_grid(g.grid, turn);
  for (int i = 0; i < 9; ++i) {
    if (!t.detected[i]) continue;
    obj.push_back(cv_point(sticker_centre(geo, g.face, i / 3, i % 3)));
    img.push_back(t.centres[i]);
  }
}

double rms(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img,
           const cv::Vec3d& rvec, const cv::Vec3d& tvec, const cv::Matx33d& K) {
  std::vector<cv::Point2d> proj;
  cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), proj);
  double s = 0;
  for (std::size_t i = 0; i < obj.size(); ++i) s += std::pow(cv::norm(proj[i] - img[i]), 2);
  return std::sqrt(s / static_cast<double>(obj.size()));
}

bool faces_camera(cube::Face face, const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                  const CubeGeometry& geo) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  const Eigen::Vector3d n = face_frame(face).normal;
  const cv::Vec3d nc = R * cv::Vec3d(n.x(), n.y(), n.z());
  const cv::Vec3d c = 0.5 * geo.edge() * nc + tvec;  // the face's centre
  return nc.dot(c) < 0;
}

// Completes a pose seeded from grid 0 (turn t0): each other grid takes its best-fitting turn.
Hypothesis complete(const std::vector<IdentifiedGrid>& grids, int t0, const cv::Vec3d& rvec0,
                    const cv::Vec3d& tvec0, const cv::Matx33d& K, const CubeGeometry& geo) {
  Hypothesis h;
  h.rvec = rvec0;
  h.tvec = tvec0;
  h.turns.assign(grids.size(), 0);
  h.turns[0] = t0;
  if (!faces_camera(grids[0].face, rvec0, tvec0, geo) || tvec0[2] <= 0) return h;
  for (std::size_t g = 1; g < grids.size(); ++g) {
    if (!faces_camera(grids[g].face, rvec0, tvec0, geo))
      return h;  // this pose cannot show that face
    double best = kInf;
    for (int t = 0; t < 4; ++t) {
      std::vector<cv::Point3d> obj;
      std::vector<cv::Point2d> img;
      add_points(grids[g], t, geo, obj, img);
      const double e = rms(obj, img, rvec0, tvec0, K);
      if (e < best) best = e, h.turns[g] = t;
    }
  }
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (std::size_t g = 0; g < grids.size(); ++g) add_points(grids[g], h.turns[g], geo, obj, img);
  cv::solvePnPRefineLM(obj, img, K, cv::noArray(), h.rvec, h.tvec);
  h.rms = rms(obj, img, h.rvec, h.tvec, K);
  // Once more without centres far off the fit (a sticker outline cut by a finger or glare).
  std::vector<cv::Point2d> proj;
  cv::projectPoints(obj, h.rvec, h.tvec, K, cv::noArray(), proj);
  std::vector<cv::Point3d> obj_in;
  std::vector<cv::Point2d> img_in;
  for (std::size_t i = 0; i < obj.size(); ++i)
    if (cv::norm(proj[i] - img[i]) < std::max(2.5 * h.rms, 0.2))
      obj_in.push_back(obj[i]), img_in.push_back(img[i]);
  if (obj_in.size() >= 6 && obj_in.size() < obj.size()) {
    cv::solvePnPRefineLM(obj_in, img_in, K, cv::noArray(), h.rvec, h.tvec);
    h.rms = rms(obj_in, img_in, h.rvec, h.tvec, K);
    obj = std::move(obj_in);
    img = std::move(img_in);
  }
  h.obj = std::move(obj);
  h.img = std::move(img);
  return h;
}

double rotation_angle(const cv::Vec3d& a, const cv::Vec3d& b) {
  cv::Matx33d R_a, R_b;
  cv::Rodrigues(a, R_a);
  cv::Rodrigues(b, R_b);
  cv::Vec3d r;
  cv::Rodrigues(R_a.t() * R_b, r);
  return cv::norm(r);
}

Eigen::Isometry3d to_isometry(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d R_e;
  cv::cv2eigen(R, R_e);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_e;
  T.translation() = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
  return T;
}

bool near_expected(const Eigen::Isometry3d& T_world_cube, const LocalizeOptions& o) {
  const Eigen::Isometry3d& e = *o.expected_T_world_cube;
  const double angle = Eigen::AngleAxisd(e.linear().transpose() * T_world_cube.linear()).angle();
  return (T_world_cube.translation() - e.translation()).norm() <= o.expected_gate_m &&
         angle <= o.expected_gate_rad;
}

// Standard deviations of the fitted pose (largest principal axis): position of the cube's centre
// (m) and rotation (rad), from the reprojection Jacobian and the residual noise.
std::pair<double, double> pose_sigma(const Hypothesis& h, const cv::Matx33d& K,
                                     double min_noise_px) {
  const auto n = static_cast<int>(h.obj.size());
  if (n < 4) return {kInf, kInf};
  std::vector<cv::Point2d> proj;
  cv::Mat J;
  cv::projectPoints(h.obj, h.rvec, h.tvec, K, cv::noArray(), proj, J);
  double ssr = 0;
  for (int i = 0; i < n; ++i) ssr += std::pow(cv::norm(proj[i] - h.img[i]), 2);
  const double var = std::max(ssr / std::max(2 * n - 6, 1), min_noise_px * min_noise_px);
  const cv::Mat J6 = J.colRange(0, 6);
  cv::Mat cov;
  if (cv::invert(J6.t() * J6, cov, cv::DECOMP_SVD) == 0) return {kInf, kInf};
  cov *= var;
  cv::Mat ev_r, ev_t;
  cv::eigen(cov(cv::Rect(0, 0, 3, 3)), ev_r);
  cv::eigen(cov(cv::Rect(3, 3, 3, 3)), ev_t);
  return {std::sqrt(std::max(ev_t.at<double>(0), 0.0)),
          std::sqrt(std::max(ev_r.at<double>(0), 0.0))};
}

// Labels every sticker of every grid and keeps one grid per face (the best-seen one).
std::vector<IdentifiedGrid> identify(const std::vector<FaceGrid>& grids,
                                     const ColourScheme& scheme) {
  std::vector<StickerRgb> rgb;
  std::vector<double> weights;
  std::vector<int> groups;
  for (std::size_t g = 0; g < grids.size(); ++g)
    for (int i = 0; i < 9; ++i) {
      rgb.push_back(grids[g].colours[i]);
      weights.push_back(grids[g].detected[i] ? 1.0 : 0.1);
      groups.push_back(static_cast<int>(g));
    }
  const std::vector<StickerLabel> labels = classify_stickers(rgb, weights, groups, scheme);
  std::vector<IdentifiedGrid> out;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    IdentifiedGrid ig{grids[g], cube::Face::U, {}, {}};
    for (int i = 0; i < 9; ++i) {
      const StickerLabel& l = labels[g * 9 + static_cast<std::size_t>(i)];
      ig.labels[i] = l.face;
      ig.certain[i] = l.certain;
    }
    ig.face = ig.labels[4];
    // A hidden centre, or one whose colour is not clearly one face's, cannot name the face.
    if (!grids[g].detected[4] || !ig.certain[4]) continue;
    bool duplicate = false;
    for (auto& other : out)
      if (other.face == ig.face) {
        duplicate = true;
        if (ig.grid.detected_count() > other.grid.detected_count()) other = ig;
      }
    if (!duplicate) out.push_back(ig);
  }
  std::sort(out.begin(), out.end(), [](const IdentifiedGrid& a, const IdentifiedGrid& b) {
    return a.grid.detected_count() * a.grid.pitch_px > b.grid.detected_count() * b.grid.pitch_px;
  });
  return out;
}

}  // namespace

CubePose localize_cube(const cv::Mat& bgr, const effector::CameraInfo& camera,
                       const CubeGeometry& geometry, const LocalizeOptions& o) {
  CubePose pose;
  const auto& k = camera.intrinsics;
  if (bgr.cols != k.width || bgr.rows != k.height)
    throw std::invalid_argument("localize: image is " + std::to_string(bgr.cols) + "x" +
                                std::to_string(bgr.rows) + " but camera '" + camera.name + "' is " +
                                std::to_string(k.width) + "x" + std::to_string(k.height));
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<IdentifiedGrid> grids = identify(detect_face_grids(bgr, o.detector), o.scheme);
  if (grids.empty()) {
    pose.failure = "no cube found";
    return pose;
  }
  std::vector<Hypothesis> hyps;
  for (int t0 = 0; t0 < 4; ++t0) {
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    add_points(grids[0], t0, geometry, obj, img);
    if (obj.size() < 4) continue;
    std::vector<cv::Mat> rvecs, tvecs;
    cv::solvePnPGeneric(obj, img, K, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
    for (std::size_t s = 0; s < rvecs.size(); ++s)
      hyps.push_back(complete(grids, t0, cv::Vec3d(rvecs[s]), cv::Vec3d(tvecs[s]), K, geometry));
  }
  std::sort(hyps.begin(), hyps.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.rms < b.rms; });
  if (o.expected_T_world_cube && !hyps.empty()) {
    std::erase_if(hyps, [&](const Hypothesis& h) {
      return !near_expected(camera.T_world_camera * to_isometry(h.rvec, h.tvec), o);
    });
    if (hyps.empty()) {
      pose.failure = "no cube pose near the expected one (within the gates)";
      return pose;
    }
  }
  if (hyps.empty() || !(hyps[0].rms <= o.max_rms_px)) {
    pose.failure = "no cube found (no pose fits the sticker grids)";
    return pose;
  }
  const Hypothesis& best = hyps[0];
  double runner_up = kInf;
  for (std::size_t i = 1; i < hyps.size(); ++i)
    if (rotation_angle(hyps[i].rvec, best.rvec) > 0.1 ||
        cv::norm(hyps[i].tvec - best.tvec) > 0.005) {
      runner_up = hyps[i].rms;
      break;
    }
  pose.rms_px = best.rms;
  pose.runner_up_rms_px = runner_up;
  if (runner_up < std::max(o.ambiguity_ratio * best.rms, best.rms + o.ambiguity_floor_px)) {
    pose.failure = grids.size() == 1 ? "ambiguous: only one face seen, its rotation is unknown"
                                     : "ambiguous: two cube orientations fit the stickers";
    return pose;
  }
  std::tie(pose.position_sigma_m, pose.angle_sigma_rad) = pose_sigma(best, K, o.min_noise_px);
  if (o.sigmas * pose.position_sigma_m > o.max_position_error_m ||
      (grids.size() == 2 ? o.two_face_angle_sigmas : o.sigmas) * pose.angle_sigma_rad >
          o.max_angle_error_rad) {
    pose.failure = "pose too uncertain: " + std::to_string(1e3 * pose.position_sigma_m) + " mm, " +
                   std::to_string(pose.angle_sigma_rad * 180 / M_PI) +
                   " deg standard deviation (cube too small in the image or too few stickers)";
    return pose;
  }
  pose.found = true;
  pose.T_camera_cube = to_isometry(best.rvec, best.tvec);
  pose.T_world_cube = camera.T_world_camera * pose.T_camera_cube;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const FaceGrid t = rotate_grid(grids[g].grid, best.turns[g]);
    pose.points += t.detected_count();
    SeenFace f{grids[g].face, std::string(9, '?'), t.detected};
    const std::array<cube::Face, 9> labels = rotate_cells(grids[g].labels, best.turns[g]);
    const std::array<bool, 9> certain = rotate_cells(grids[g].certain, best.turns[g]);
    // A sticker not seen whole (a finger over it, glare) or of an uncertain colour is not read.
    for (int i = 0; i < 9; ++i)
      f.facelets[i] = t.detected[i] && certain[i] ? cube::face_letter(labels[i]) : '?';
    pose.faces.push_back(f);
  }
  // Confidence: how well the grid fits (a fraction of a pixel is normal), how many stickers
  // carry it, and how far ahead of the runner-up it is.
  const double fit = std::exp(-0.5 * std::pow(best.rms / 0.5, 2));
  const double support = std::min(1.0, pose.points / 18.0);
  const double margin = std::isfinite(runner_up) ? 1.0 - best.rms / runner_up : 1.0;
  pose.confidence = std::clamp(fit * support * margin, 0.0, 1.0);
  return pose;
}

}  // namespace bimanip::vision
