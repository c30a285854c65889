#include "bimanip/vision/colour_resolver.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "vision/cubie_placement_search.hpp"
#include "vision/facelet_faces.hpp"

namespace bimanip::vision {
namespace {

using detail::kFacelets;
namespace tables = cube::facelet_tables;
using Vec = cv::Vec3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<Vec, kFacelets> to_weighted_lab(const CubeColours& rgb, double lightness_weight) {
  cv::Mat m(1, kFacelets, CV_32FC3);
  for (int i = 0; i < kFacelets; ++i)
    for (int c = 0; c < 3; ++c) m.at<cv::Vec3f>(0, i)[c] = static_cast<float>(rgb[i][c] / 255.0);
  cv::cvtColor(m, m, cv::COLOR_RGB2Lab);
  std::array<Vec, kFacelets> lab{};
  for (int i = 0; i < kFacelets; ++i) {
    const cv::Vec3f v = m.at<cv::Vec3f>(0, i);
    lab[i] = Vec(lightness_weight * v[0], v[1], v[2]);
  }
  return lab;
}

std::size_t face(cube::Face f) { return static_cast<std::size_t>(f); }

double sq(const Vec& a, const Vec& b) {
  const Vec d = a - b;
  return d.dot(d);
}

// One valid cube reading and its cost under the current class means.
struct Candidate {
  double cost = kInf;
  std::array<int, kFacelets> faces{};
};

using CornerSearch = detail::CubiePlacementSearch<cube::kCorners, 3>;
using EdgeSearch = detail::CubiePlacementSearch<cube::kEdges, 2>;

class Solver {
 public:
  Solver(const std::array<Vec, kFacelets>& lab, const StickerWeights& w) : lab_(lab), w_(w) {}

  // The best and second-best valid readings whose cost is at most upper_bound.
  std::array<Candidate, 2> solve(const std::array<Vec, 6>& means, double upper_bound) {
    CornerSearch::Costs cc{};
    for (int s = 0; s < cube::kCorners; ++s)
      for (int j = 0; j < cube::kCorners; ++j)
        for (int o = 0; o < 3; ++o) {
          double c = 0;
          for (int n = 0; n < 3; ++n)
            c += cost(tables::kCornerFacelet[s][(n + o) % 3],
                      means[face(tables::kCornerColour[j][n])]);
          cc[s][j][o] = c;
        }
    EdgeSearch::Costs ec{};
    for (int s = 0; s < cube::kEdges; ++s)
      for (int j = 0; j < cube::kEdges; ++j)
        for (int o = 0; o < 2; ++o) {
          double c = 0;
          for (int n = 0; n < 2; ++n)
            c += cost(tables::kEdgeFacelet[s][(n + o) % 2], means[face(tables::kEdgeColour[j][n])]);
          ec[s][j][o] = c;
        }
    double centres = 0;
    for (int f = 0; f < 6; ++f) centres += cost(f * 9 + 4, means[f]);
    // Each half is bounded using the cheapest conceivable cost of the other half.
    const double corner_floor = min_total(cc), edge_floor = min_total(ec);
    const auto corners = corner_search_.run(cc, upper_bound - centres - edge_floor);
    const auto edges = edge_search_.run(ec, upper_bound - centres - corner_floor);

    std::array<Candidate, 2> best{};
    for (int par = 0; par < 2; ++par)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const double cost = centres + corners[par][a].cost + edges[par][b].cost;
          if (!(cost < best[1].cost)) continue;
          Candidate c{cost, faces_of(corners[par][a], edges[par][b])};
          if (cost < best[0].cost) {
            best[1] = best[0];
            best[0] = c;
          } else {
            best[1] = c;
          }
        }
    return best;
  }

 private:
  [[nodiscard]] double cost(int facelet, const Vec& mean) const {
    return w_[facelet] * sq(lab_[facelet], mean);
  }

  template <typename Costs>
  static double min_total(const Costs& costs) {
    double total = 0;
    for (const auto& slot : costs) {
      double m = kInf;
      for (const auto& cubie : slot)
        for (double c : cubie) m = std::min(m, c);
      total += m;
    }
    return total;
  }

  static std::array<int, kFacelets> faces_of(const detail::Placement<cube::kCorners, 3>& corners,
                                             const detail::Placement<cube::kEdges, 2>& edges) {
    cube::CubieCube c;
    c.cp = corners.cubie;
    c.co = corners.ori;
    c.ep = edges.cubie;
    c.eo = edges.ori;
    return detail::facelet_faces(c);
  }

  const std::array<Vec, kFacelets>& lab_;
  const StickerWeights& w_;
  CornerSearch corner_search_;
  EdgeSearch edge_search_;
};

// Each class's mean over its stickers, weighted (a sticker never seen counts for nothing); a class
// with no weight keeps its previous mean.
std::array<Vec, 6> class_means(const std::array<Vec, kFacelets>& lab, const StickerWeights& w,
                               const std::array<int, kFacelets>& faces,
                               const std::array<Vec, 6>& previous) {
  std::array<Vec, 6> sum{};
  std::array<double, 6> weight{};
  for (int i = 0; i < kFacelets; ++i) {
    sum[faces[i]] += w[i] * lab[i];
    weight[faces[i]] += w[i];
  }
  for (int f = 0; f < 6; ++f) sum[f] = weight[f] > 0 ? sum[f] * (1.0 / weight[f]) : previous[f];
  return sum;
}

// Each face's gain: how much brighter its stickers look than their classes' means (least squares
// over the unclipped channels), the geometric mean of the gains fixed at 1. A flat face is lit
// alike all over, so the gain is its shading in that view.
std::array<double, 6> face_gains(const CubeColours& rgb, const StickerWeights& w,
                                 const std::array<int, kFacelets>& faces,
                                 const std::array<double, 6>& gains, double saturated) {
  std::array<cv::Vec3d, 6> mean{};
  std::array<double, 6> weight{};
  for (int i = 0; i < kFacelets; ++i) {
    const cv::Vec3d c(rgb[i][0], rgb[i][1], rgb[i][2]);
    mean[faces[i]] += (w[i] / gains[i / 9]) * c;
    weight[faces[i]] += w[i];
  }
  for (int k = 0; k < 6; ++k)
    if (weight[k] > 0) mean[k] *= 1.0 / weight[k];
  std::array<double, 6> num{}, den{};
  for (int i = 0; i < kFacelets; ++i)
    for (int c = 0; c < 3; ++c) {
      if (rgb[i][c] >= saturated) continue;
      num[i / 9] += w[i] * rgb[i][c] * mean[faces[i]][c];
      den[i / 9] += w[i] * mean[faces[i]][c] * mean[faces[i]][c];
    }
  std::array<double, 6> g{};
  double log_sum = 0;
  int n = 0;
  for (int f = 0; f < 6; ++f) {
    g[f] = den[f] > 0 && num[f] > 0 ? num[f] / den[f] : 1.0;
    if (den[f] > 0 && num[f] > 0) {
      log_sum += std::log(g[f]);
      ++n;
    }
  }
  const double scale = n > 0 ? std::exp(log_sum / n) : 1.0;
  for (double& x : g) x /= scale;
  return g;
}

CubeColours unshaded(const CubeColours& rgb, const std::array<double, 6>& gains) {
  CubeColours out = rgb;
  for (int i = 0; i < kFacelets; ++i)
    for (double& c : out[i]) c = std::min(255.0, c / gains[i / 9]);
  return out;
}

// The seed of a face whose centre no camera saw: the seen sticker whose chromaticity (r, g, b over
// their sum: shading does not move it) is farthest from every seen centre's. If even that one is
// nearer a seen centre than half the distance between the two closest seen centres, no seen
// sticker shows the sixth colour (a solved cube seen from above): the class is put where no
// colour is, and only unseen stickers take it.
Vec unseen_centre_seed(const CubeColours& rgb, const std::array<Vec, kFacelets>& lab,
                       const StickerWeights& w, int unseen_face) {
  const auto chroma = [&](int i) {
    const double sum = rgb[i][0] + rgb[i][1] + rgb[i][2] + 1e-9;
    return cv::Vec3d(rgb[i][0] / sum, rgb[i][1] / sum, rgb[i][2] / sum);
  };
  double closest_centres = kInf;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      if (a != unseen_face && b != unseen_face)
        closest_centres = std::min(closest_centres, sq(chroma(a * 9 + 4), chroma(b * 9 + 4)));
  double farthest = -1;
  Vec seed{};
  for (int i = 0; i < kFacelets; ++i) {
    if (w[i] <= 0 || i % 9 == 4) continue;
    double nearest = kInf;
    for (int f = 0; f < 6; ++f)
      if (f != unseen_face) nearest = std::min(nearest, sq(chroma(i), chroma(f * 9 + 4)));
    if (nearest > farthest) {
      farthest = nearest;
      seed = lab[i];
    }
  }
  if (farthest < 0.25 * closest_centres) return Vec(0.0, 1e3, 1e3);  // (half the distance)^2
  return seed;
}

void check_input(const CubeColours& rgb, const StickerWeights& w) {
  for (int i = 0; i < kFacelets; ++i)
    if (!(w[i] >= 0.0 && w[i] <= 1.0))
      throw std::invalid_argument("weight of facelet " + std::to_string(i) + " is not in 0..1");
  for (int i = 0; i < kFacelets; ++i)
    for (double v : rgb[i])
      if (!(v >= 0.0 && v <= 255.0))
        throw std::invalid_argument("sticker colour of facelet " + std::to_string(i) +
                                    " is not in 0..255");
}

}  // namespace

const char* to_string(ReadingStatus status) {
  switch (status) {
    case ReadingStatus::Ok:
      return "ok";
    case ReadingStatus::Ambiguous:
      return "ambiguous";
    case ReadingStatus::Impossible:
      return "impossible";
  }
  return "?";
}

ColourReading resolve_colours(const CubeColours& rgb, const ResolverOptions& options) {
  StickerWeights w;
  w.fill(1.0);
  return resolve_colours(rgb, w, options);
}

ColourReading resolve_colours(const CubeColours& rgb, const StickerWeights& weights,
                              const ResolverOptions& options) {
  check_input(rgb, weights);
  StickerWeights w = weights;
  std::vector<int> unseen_centres;
  for (int f = 0; f < 6; ++f) {
    if (weights[f * 9 + 4] > 0)
      w[f * 9 + 4] = std::max(w[f * 9 + 4], 0.5);  // centres name the classes
    else
      unseen_centres.push_back(f);
  }
  ColourReading reading;
  if (unseen_centres.size() > 1) {
    reading.message =
        "centres of more than one face never seen: which colour is which face's is "
        "open";
    return reading;
  }
  auto lab = to_weighted_lab(rgb, options.lightness_weight);
  std::array<double, 6> gains{1, 1, 1, 1, 1, 1};
  std::array<Vec, 6> means{};
  for (int f = 0; f < 6; ++f) means[f] = lab[f * 9 + 4];
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      if (w[a * 9 + 4] > 0 && w[b * 9 + 4] > 0 &&
          std::sqrt(sq(means[a], means[b])) < options.min_centre_distance) {
        reading.message = std::string("centres of ") + "URFDLB"[a] + " and " + "URFDLB"[b] +
                          " have the same colour";
        return reading;
      }
  for (int f : unseen_centres) means[f] = unseen_centre_seed(rgb, lab, w, f);

  Solver solver(lab, w);
  std::array<Candidate, 2> best{};
  double sigma2 = 1.0;
  // First pass: widen a bound above the unconstrained optimum until a valid reading fits under it,
  // which keeps the search small for a cube whose colours are anywhere near their classes.
  double upper_bound = 0;
  for (int i = 0; i < kFacelets; ++i) {
    double m = kInf;
    for (const Vec& mean : means) m = std::min(m, w[i] * sq(lab[i], mean));
    upper_bound += m;
  }
  for (double slack = 200.0; best[0].cost == kInf; slack *= 4.0)
    best = solver.solve(means, slack < 1e7 ? upper_bound + slack : kInf);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (it > 0) best = solver.solve(means, upper_bound);
    bool relit = false;
    if (options.per_face_gain) {
      const auto g = face_gains(rgb, w, best[0].faces, gains, options.saturated);
      for (int f = 0; f < 6; ++f) relit = relit || std::abs(g[f] - gains[f]) > 1e-3;
      gains = g;
      if (relit) lab = to_weighted_lab(unshaded(rgb, gains), options.lightness_weight);
    }
    const auto next = class_means(lab, w, best[0].faces, means);
    double residual = 0, seen = 0;
    for (int i = 0; i < kFacelets; ++i) {
      residual += w[i] * sq(lab[i], next[best[0].faces[i]]);
      seen += w[i];
    }
    // Pooled per-channel noise, floored so a noiseless synthetic cube does not look infinitely
    // sure.
    sigma2 = std::max(1.0, residual / (std::max(1.0, seen - 6.0) * 3.0));
    if (next == means && !relit) break;
    means = next;
    double cost = 0;  // the incumbent's cost under the new means bounds the next search
    for (int i = 0; i < kFacelets; ++i) cost += w[i] * sq(lab[i], means[best[0].faces[i]]);
    upper_bound = cost + 4.0 * options.ambiguity_margin * sigma2;
  }
  // The last search ran on the colours before the last relighting.
  if (options.per_face_gain) best = solver.solve(means, upper_bound);
  // The runner-up matters only within the ambiguity margin; search that far past the best.
  const double reach = best[0].cost + 4.0 * options.ambiguity_margin * sigma2;
  if (best[1].cost == kInf && upper_bound < reach) best = solver.solve(means, reach);
  reading.facelets = detail::facelet_string(best[0].faces);
  int counted = 0;
  for (int i = 0; i < kFacelets; ++i) {
    if (w[i] <= 0) continue;
    reading.mean_distance += std::sqrt(sq(lab[i], means[best[0].faces[i]]));
    ++counted;
  }
  reading.mean_distance /= std::max(1, counted);
  if (best[1].cost < kInf) reading.runner_up = detail::facelet_string(best[1].faces);
  // Without a runner-up in reach, the margin is at least the reach.
  reading.margin =
      (std::min(best[1].cost, std::max(reach, upper_bound)) - best[0].cost) / (2.0 * sigma2);
  if (reading.margin < options.ambiguity_margin) {
    reading.status = ReadingStatus::Ambiguous;
    reading.message = "two readings explain the colours about equally well: " + reading.facelets +
                      " and " + reading.runner_up;
  } else {
    reading.status = ReadingStatus::Ok;
  }
  return reading;
}

}  // namespace bimanip::vision
