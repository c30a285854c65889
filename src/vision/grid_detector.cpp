#include "bimanip/vision/grid_detector.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace bimanip::vision {
namespace {

using P = cv::Point2d;

struct Quad {
  std::array<P, 4> p;
  P centre, a, b;  // a, b: mean side vectors (p0->p1 and p0->p3 directions)
  double area = 0;
};

double cross(const P& u, const P& v) { return u.x * v.y - u.y * v.x; }
double norm(const P& u) { return std::hypot(u.x, u.y); }

// Intersection of lines p + s u and q + t v.
P intersect(const P& p, const P& u, const P& q, const P& v) {
  const double d = cross(u, v);
  if (std::abs(d) < 1e-12) return 0.5 * (p + q);
  return p + u * (cross(q - p, v) / d);
}

// Refines the corners of an approximate quad by fitting a line to the contour along each side.
std::array<P, 4> refine_corners(const std::vector<cv::Point>& contour, const std::array<P, 4>& q) {
  std::array<P, 4> origin, dir;
  for (int k = 0; k < 4; ++k) {
    const P a = q[k], b = q[(k + 1) % 4];
    const P u = (b - a) * (1.0 / std::max(norm(b - a), 1e-9));
    const double len = norm(b - a);
    std::vector<cv::Point2f> pts;
    for (const cv::Point& c : contour) {
      const P d = P(c) - a;
      const double t = d.dot(u) / len, off = std::abs(cross(u, d));
      if (t > 0.15 && t < 0.85 && off < std::max(1.5, 0.08 * len)) pts.emplace_back(c);
    }
    origin[k] = a;
    dir[k] = u;
    if (pts.size() >= 4) {
      cv::Vec4f line;
      cv::fitLine(pts, line, cv::DIST_HUBER, 0, 0.01, 0.01);
      origin[k] = P(line[2], line[3]);
      dir[k] = P(line[0], line[1]);
    }
  }
  std::array<P, 4> out;
  for (int k = 0; k < 4; ++k)
    out[k] = intersect(origin[(k + 3) % 4], dir[(k + 3) % 4], origin[k], dir[k]);
  return out;
}

double mean_at(const cv::Mat& v, const std::vector<P>& pts) {
  double s = 0;
  int n = 0;
  for (const P& p : pts) {
    const int x = cvRound(p.x), y = cvRound(p.y);
    if (x < 0 || y < 0 || x >= v.cols || y >= v.rows) continue;
    s += v.at<std::uint8_t>(y, x);
    ++n;
  }
  return n > 0 ? s / n : 0.0;
}

// Points on the quad scaled by `s` about its centre.
std::vector<P> ring(const Quad& q, double s, int per_side) {
  std::vector<P> pts;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < per_side; ++i) {
      const P a = q.centre + (q.p[k] - q.centre) * s,
              b = q.centre + (q.p[(k + 1) % 4] - q.centre) * s;
      pts.push_back(a + (b - a) * ((i + 0.5) / per_side));
    }
  return pts;
}

std::optional<Quad> fit_quad(const std::vector<cv::Point>& contour, const cv::Mat& value,
                             double min_side) {
  const double area = cv::contourArea(contour);
  if (area < min_side * min_side) return std::nullopt;
  std::vector<cv::Point> approx;
  cv::approxPolyDP(contour, approx, 0.05 * cv::arcLength(contour, true), true);
  if (approx.size() != 4 || !cv::isContourConvex(approx)) return std::nullopt;
  const double quad_area = cv::contourArea(approx);
  if (area < 0.8 * quad_area || area > 1.2 * quad_area) return std::nullopt;
  std::array<P, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = approx[static_cast<std::size_t>(k)];
  double lo = 1e300, hi = 0;
  for (int k = 0; k < 4; ++k) {
    lo = std::min(lo, norm(q[(k + 1) % 4] - q[k]));
    hi = std::max(hi, norm(q[(k + 1) % 4] - q[k]));
  }
  if (lo < min_side || lo < 0.2 * hi) return std::nullopt;
  Quad out;
  out.p = refine_corners(contour, q);
  for (int k = 0; k < 4; ++k)
    if (norm(out.p[k] - q[k]) > 0.3 * lo) return std::nullopt;
  out.centre = intersect(out.p[0], out.p[2] - out.p[0], out.p[1], out.p[3] - out.p[1]);
  out.a = 0.5 * ((out.p[1] - out.p[0]) + (out.p[2] - out.p[3]));
  out.b = 0.5 * ((out.p[3] - out.p[0]) + (out.p[2] - out.p[1]));
  out.area = quad_area;
  // A sticker is brighter than the body just outside its sides (sampled at the middle of the
  // gap to the next sticker, ~0.09 of its side out). At least two sides: a sticker on a face's rim
  // may have the background just past its outer sides, and a corner sticker has two inner sides.
  const double inside = mean_at(value, ring(out, 0.5, 4));
  const double offset = std::max(1.0, 0.09 * hi);
  int dark_sides = 0;
  for (int k = 0; k < 4; ++k) {
    const P a = out.p[k], b = out.p[(k + 1) % 4];
    P n(b.y - a.y, a.x - b.x);
    n *= 1.0 / std::max(norm(n), 1e-9);
    if (n.dot(0.5 * (a + b) - out.centre) < 0) n = -n;
    std::vector<P> side;
    for (int i = 0; i < 6; ++i) side.push_back(a + (b - a) * ((i + 0.5) / 6) + n * offset);
    dark_sides += inside >= 1.4 * mean_at(value, side) + 10 ? 1 : 0;
  }
  if (dark_sides < 2) return std::nullopt;
  return out;
}

// Candidate sticker outlines in one single-channel image, at several thresholds.
void add_quads(const cv::Mat& channel, const GridDetectorOptions& o, std::vector<Quad>& quads) {
  for (int t : {45, 80, 120, 170}) {
    cv::Mat bin = channel > t;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(bin, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    for (const auto& c : contours) {
      if (c.size() < 12 || c.size() > static_cast<std::size_t>(bin.cols + bin.rows)) continue;
      if (auto q = fit_quad(c, channel, o.min_sticker_px)) quads.push_back(*q);
    }
  }
}

std::vector<Quad> find_quads(const cv::Mat& bgr_small, const GridDetectorOptions& o) {
  std::array<cv::Mat, 3> ch;
  cv::split(bgr_small, ch);
  cv::Mat value, low;
  cv::max(ch[0], ch[1], value);
  cv::max(value, ch[2], value);
  cv::min(ch[0], ch[1], low);
  cv::min(low, ch[2], low);
  std::vector<Quad> quads;
  // Brightness (max of R, G, B) separates stickers from the black body; chroma (max - min) also
  // separates coloured stickers from a bright grey background they touch at a face's rim.
  add_quads(value, o, quads);
  add_quads(value - low, o, quads);
  // The same sticker found at several thresholds: keep the median-sized outline.
  std::sort(quads.begin(), quads.end(),
            [](const Quad& x, const Quad& y) { return x.area < y.area; });
  std::vector<Quad> unique;
  std::vector<bool> used(quads.size(), false);
  for (std::size_t i = 0; i < quads.size(); ++i) {
    if (used[i]) continue;
    std::vector<std::size_t> same;
    for (std::size_t j = i; j < quads.size(); ++j)
      if (!used[j] && norm(quads[j].centre - quads[i].centre) < 0.25 * std::sqrt(quads[i].area) &&
          quads[j].area < 1.6 * quads[i].area) {
        same.push_back(j);
        used[j] = true;
      }
    unique.push_back(quads[same[same.size() / 2]]);
  }
  return unique;
}

// Side vectors of q matched in direction and sign to (A, B); nullopt if they do not match.
std::optional<std::pair<P, P>> aligned_sides(const Quad& q, const P& A, const P& B) {
  P a = q.a, b = q.b;
  if (std::abs(a.dot(A)) / norm(a) < std::abs(b.dot(A)) / norm(b)) std::swap(a, b);
  if (a.dot(A) < 0) a = -a;
  if (b.dot(B) < 0) b = -b;
  const auto similar = [](const P& u, const P& v) {
    const double r = norm(u) / norm(v);
    return r > 0.75 && r < 1.33 && std::abs(cross(u, v)) / (norm(u) * norm(v)) < 0.2;
  };
  if (!similar(a, A) || !similar(b, B)) return std::nullopt;
  return std::pair{a, b};
}

struct Lattice {
  std::map<std::pair<int, int>, int> cells;  // (x, y) -> quad index
  P A, B;                                    // the seed's sides
};

Lattice grow_lattice(const std::vector<Quad>& quads, int seed, std::vector<bool> visited) {
  Lattice l;
  l.A = quads[seed].a;
  l.B = quads[seed].b;
  struct Node {
    int index, x, y;
    P A, B;
  };
  std::vector<Node> queue{{seed, 0, 0, l.A, l.B}};
  visited[seed] = true;
  l.cells[{0, 0}] = seed;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Node n = queue[head];
    for (std::size_t j = 0; j < quads.size(); ++j) {
      if (visited[j]) continue;
      const P d = quads[j].centre - quads[n.index].centre;
      const double det = cross(n.A, n.B);
      if (std::abs(det) < 1e-9) continue;
      const double l1 = cross(d, n.B) / det, l2 = cross(n.A, d) / det;  // d = l1 A + l2 B
      int dx = 0, dy = 0;
      if (std::abs(l1) > 1.0 && std::abs(l1) < 1.6 && std::abs(l2) < 0.25)
        dx = l1 > 0 ? 1 : -1;
      else if (std::abs(l2) > 1.0 && std::abs(l2) < 1.6 && std::abs(l1) < 0.25)
        dy = l2 > 0 ? 1 : -1;
      else
        continue;
      const auto sides = aligned_sides(quads[j], n.A, n.B);
      if (!sides) continue;
      const std::pair<int, int> cell{n.x + dx, n.y + dy};
      if (l.cells.count(cell)) continue;
      visited[j] = true;
      l.cells[cell] = static_cast<int>(j);
      queue.push_back({static_cast<int>(j), cell.first, cell.second, sides->first, sides->second});
    }
  }
  return l;
}

// Median colour of the inner part of sticker `cell` (0.6 of its pitch, sampled through the
// homography so a foreshortened sticker is sampled inside its outline); specular glare
// (near-white pixels) is left out unless it is most of the patch (then the sticker is white).
StickerRgb median_patch(const cv::Mat& bgr, const cv::Matx33d& H, int cell, double pitch_px) {
  const int n = std::clamp(static_cast<int>(0.5 * pitch_px), 5, 25);
  std::array<std::vector<std::uint8_t>, 3> all, matte;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = cell % 3 - 1 + 0.6 * ((i + 0.5) / n - 0.5),
                   v = cell / 3 - 1 + 0.6 * ((j + 0.5) / n - 0.5);
      const cv::Vec3d p = H * cv::Vec3d(u, v, 1.0);
      const int x = cvRound(p[0] / p[2]), y = cvRound(p[1] / p[2]);
      if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) continue;
      const cv::Vec3b px = bgr.at<cv::Vec3b>(y, x);
      const bool glare = std::min({px[0], px[1], px[2]}) > 235;
      for (int k = 0; k < 3; ++k) {
        all[k].push_back(px[k]);
        if (!glare) matte[k].push_back(px[k]);
      }
    }
  auto& v = matte[0].size() >= all[0].size() / 4 ? matte : all;
  StickerRgb rgb{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    if (v[k].empty()) continue;
    auto mid = v[k].begin() + static_cast<std::ptrdiff_t>(v[k].size() / 2);
    std::nth_element(v[k].begin(), mid, v[k].end());
    rgb[2 - k] = *mid;
  }
  return rgb;
}

// Fits the face grid to a lattice whose cells fit in 3x3; nullopt if it is not a planar 3x3 grid.
std::optional<FaceGrid> fit_grid(const Lattice& l, const std::vector<Quad>& quads,
                                 const cv::Mat& bgr, double scale, const GridDetectorOptions& o,
                                 std::vector<int>& used) {
  // Faces seen from outside are right-handed in the image (x right, y down); mirror y if not.
  const int ysign = cross(l.A, l.B) > 0 ? 1 : -1;
  // The 3x3 window holding the most stickers (a stray quad may have joined at the rim).
  int x0 = 0, y0 = 0, most = -1;
  for (const auto& [origin, q0] : l.cells)
    for (int ox = origin.first - 2; ox <= origin.first; ++ox)
      for (int oy = ysign * origin.second - 2; oy <= ysign * origin.second; ++oy) {
        int n = 0, xmin = 3, xmax = -1, ymin = 3, ymax = -1;
        for (const auto& [cell, q] : l.cells) {
          const int x = cell.first - ox, y = ysign * cell.second - oy;
          if (x < 0 || x > 2 || y < 0 || y > 2) continue;
          ++n;
          xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y),
          ymax = std::max(ymax, y);
        }
        // Only a window the stickers span fully pins down which sticker is the centre.
        if (n > most && xmin == 0 && xmax == 2 && ymin == 0 && ymax == 2)
          most = n, x0 = ox, y0 = oy;
      }
  if (most < o.min_stickers) return std::nullopt;
  FaceGrid g;
  std::vector<cv::Point2d> lattice, image;
  std::vector<int> members;
  const auto to_full = [scale](const P& p) {
    return (p + P(0.5, 0.5)) * (1.0 / scale) - P(0.5, 0.5);
  };
  for (const auto& [cell, q] : l.cells) {
    const int col = cell.first - x0, row = ysign * cell.second - y0;
    if (col < 0 || col > 2 || row < 0 || row > 2) continue;
    lattice.emplace_back(col - 1, row - 1);
    members.push_back(q);
    image.push_back(to_full(quads[static_cast<std::size_t>(q)].centre));
    g.centres[static_cast<std::size_t>(row * 3 + col)] = image.back();
    g.detected[static_cast<std::size_t>(row * 3 + col)] = true;
  }
  // Least squares first for the scale, then again without centres that disagree with it (a
  // sticker outline cut by an occluder or glare has its centre off).
  cv::Mat H = cv::findHomography(lattice, image, 0);
  if (H.empty()) return std::nullopt;
  const auto apply = [](const cv::Matx33d& h, const P& q) {
    const cv::Vec3d p = h * cv::Vec3d(q.x, q.y, 1.0);
    return P(p[0] / p[2], p[1] / p[2]);
  };
  g.homography = cv::Matx33d(H);
  const double pitch0 = 0.5 *
                        (norm(apply(g.homography, {1, 0}) - apply(g.homography, {-1, 0})) +
                         norm(apply(g.homography, {0, 1}) - apply(g.homography, {0, -1}))) /
                        2.0;
  std::vector<unsigned char> inlier(lattice.size(), 1);
  for (std::size_t i = 0; i < lattice.size(); ++i)
    if (norm(apply(g.homography, lattice[i]) - image[i]) > 0.06 * pitch0) {
      H = cv::findHomography(lattice, image, cv::RANSAC, 0.04 * pitch0, inlier);
      if (H.empty()) return std::nullopt;
      g.homography = cv::Matx33d(H);
      break;
    }
  double sq = 0;
  int inliers = 0;
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    const int cell = static_cast<int>((lattice[i].y + 1) * 3 + (lattice[i].x + 1));
    if (!inlier[i]) {
      g.detected[static_cast<std::size_t>(cell)] = false;
      continue;
    }
    const P d = apply(g.homography, lattice[i]) - image[i];
    sq += d.dot(d);
    ++inliers;
    used.push_back(members[i]);
  }
  if (inliers < o.min_stickers) return std::nullopt;
  g.residual_px = std::sqrt(sq / inliers);
  for (int i = 0; i < 9; ++i)
    if (!g.detected[static_cast<std::size_t>(i)])
      g.centres[static_cast<std::size_t>(i)] = apply(g.homography, {i % 3 - 1.0, i / 3 - 1.0});
  double pitch = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 2; ++c)
      pitch += norm(g.centres[static_cast<std::size_t>(r * 3 + c + 1)] -
                    g.centres[static_cast<std::size_t>(r * 3 + c)]) +
               norm(g.centres[static_cast<std::size_t>((c + 1) * 3 + r)] -
                    g.centres[static_cast<std::size_t>(c * 3 + r)]);
  g.pitch_px = pitch / 12.0;
  if (g.residual_px > 0.05 * g.pitch_px) return std::nullopt;
  for (int i = 0; i < 9; ++i)
    g.colours[static_cast<std::size_t>(i)] = median_patch(bgr, g.homography, i, g.pitch_px);
  return g;
}

}  // namespace

std::vector<FaceGrid> detect_face_grids(const cv::Mat& bgr, const GridDetectorOptions& o) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("detect_face_grids: expected an 8-bit BGR image");
  const double scale =
      std::min(1.0, static_cast<double>(o.max_side) / std::max(bgr.cols, bgr.rows));
  cv::Mat small = bgr;
  if (scale < 1.0) cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
  if (o.smoothing_px > 0) {  // sensor noise breaks thin body gaps into false bridges
    cv::Mat smoothed;
    cv::GaussianBlur(small, smoothed, cv::Size(0, 0), o.smoothing_px);
    small = smoothed;
  }
  const std::vector<Quad> quads = find_quads(small, o);
  std::vector<bool> claimed(quads.size(), false);
  std::vector<FaceGrid> grids;
  // Seed from the largest stickers first: the nearest, best-seen face.
  std::vector<int> order(quads.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return quads[x].area > quads[y].area; });
  for (int seed : order) {
    if (claimed[static_cast<std::size_t>(seed)]) continue;
    // Quads outside the accepted window stay free to seed or join another face.
    const Lattice l = grow_lattice(quads, seed, claimed);
    std::vector<int> used;
    if (auto g = fit_grid(l, quads, bgr, scale, o, used)) {
      grids.push_back(*g);
      for (int q : used) claimed[static_cast<std::size_t>(q)] = true;
    }
  }
  return grids;
}

cv::Mat draw_face_grids(const cv::Mat& bgr, const std::vector<FaceGrid>& grids) {
  cv::Mat out = bgr.clone();
  for (const FaceGrid& g : grids) {
    const int thick = std::max(1, static_cast<int>(g.pitch_px / 25));
    std::vector<cv::Point> outline;
    for (const auto& [x, y] : {std::pair{-1.5, -1.5}, {1.5, -1.5}, {1.5, 1.5}, {-1.5, 1.5}}) {
      const cv::Vec3d p = g.homography * cv::Vec3d(x, y, 1.0);
      outline.emplace_back(cvRound(p[0] / p[2]), cvRound(p[1] / p[2]));
    }
    cv::polylines(out, outline, true, cv::Scalar(255, 0, 255), thick, cv::LINE_AA);
    for (int i = 0; i < 9; ++i) {
      const cv::Point c(cvRound(g.centres[i].x), cvRound(g.centres[i].y));
      cv::circle(out, c, std::max(2, static_cast<int>(0.2 * g.pitch_px)),
                 g.detected[i] ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), thick, cv::LINE_AA);
    }
    cv::arrowedLine(out, cv::Point(g.centres[0]), cv::Point(g.centres[2]), cv::Scalar(255, 255, 0),
                    thick);
  }
  return out;
}

}  // namespace bimanip::vision
