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

std::array<Vec, 6> class_means(const std::array<Vec, kFacelets>& lab,
                               const std::array<int, kFacelets>& faces) {
  std::array<Vec, 6> sum{};
  for (int i = 0; i < kFacelets; ++i) sum[faces[i]] += lab[i];
  for (auto& s : sum) s *= 1.0 / 9.0;
  return sum;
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
  StickerWeights w = weights;
  for (int f = 0; f < 6; ++f)
    w[f * 9 + 4] = std::max(w[f * 9 + 4], 0.5);  // centres name the classes
  check_input(rgb, weights);
  const auto lab = to_weighted_lab(rgb, options.lightness_weight);
  ColourReading reading;
  std::array<Vec, 6> means{};
  for (int f = 0; f < 6; ++f) means[f] = lab[f * 9 + 4];
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      if (std::sqrt(sq(means[a], means[b])) < options.min_centre_distance) {
        reading.message = std::string("centres of ") + "URFDLB"[a] + " and " + "URFDLB"[b] +
                          " have the same colour";
        return reading;
      }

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
    const auto next = class_means(lab, best[0].faces);
    double residual = 0;
    for (int i = 0; i < kFacelets; ++i) residual += sq(lab[i], next[best[0].faces[i]]);
    // Pooled per-channel noise, floored so a noiseless synthetic cube does not look infinitely
    // sure.
    sigma2 = std::max(1.0, residual / ((kFacelets - 6) * 3.0));
    if (next == means) break;
    means = next;
    double cost = 0;  // the incumbent's cost under the new means bounds the next search
    for (int i = 0; i < kFacelets; ++i) cost += w[i] * sq(lab[i], means[best[0].faces[i]]);
    upper_bound = cost + 4.0 * options.ambiguity_margin * sigma2;
  }
  // The runner-up matters only within the ambiguity margin; search that far past the best.
  const double reach = best[0].cost + 4.0 * options.ambiguity_margin * sigma2;
  if (best[1].cost == kInf && upper_bound < reach) best = solver.solve(means, reach);
  reading.facelets = detail::facelet_string(best[0].faces);
  for (int i = 0; i < kFacelets; ++i)
    reading.mean_distance += std::sqrt(sq(lab[i], means[best[0].faces[i]]));
  reading.mean_distance /= kFacelets;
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
