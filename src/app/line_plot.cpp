#include "app/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace bimanip::app {
namespace {

// NOLINTNEXTLINE(modernize-return-braced-init-list): braces would narrow the ints to double
cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c[2], c[1], c[0]); }

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const double m = 0.05 * (hi - lo);
    lo -= m;
    hi += m;
  }
};

// Maps data to pixels inside the frame left..right, top..bottom.
struct Frame {
  int left, top, right, bottom;
  Range x, y;
  [[nodiscard]] cv::Point at(double vx, double vy) const {
    const double u = left + (vx - x.lo) / (x.hi - x.lo) * (right - left);
    const double v = bottom - (vy - y.lo) / (y.hi - y.lo) * (bottom - top);
    return {static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))};
  }
};

std::string tick(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
}

Frame frame_for(const LinePlot& plot, int width, int height) {
  Frame f{70, 34, width - 20, height - 46, {}, {}};
  for (const PlotSeries& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot '" + plot.title + "': series '" + s.label +
                                  "' has different x and y counts");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      f.x.add(s.x[i]);
      f.y.add(s.y[i]);
    }
  }
  if (!std::isfinite(f.x.lo)) throw std::invalid_argument("plot '" + plot.title + "': no data");
  if (plot.level) f.y.add(*plot.level);
  f.y.add(0.0);
  f.y.pad();
  return f;
}

void draw_axes(cv::Mat& img, const LinePlot& plot, const Frame& f) {
  const cv::Scalar grid(215, 215, 215), ink(60, 60, 60);
  for (int i = 0; i <= 5; ++i) {
    const double vx = f.x.lo + i * (f.x.hi - f.x.lo) / 5, vy = f.y.lo + i * (f.y.hi - f.y.lo) / 5;
    const cv::Point px = f.at(vx, f.y.lo), py = f.at(f.x.lo, vy);
    cv::line(img, {px.x, f.top}, {px.x, f.bottom}, grid);
    cv::line(img, {f.left, py.y}, {f.right, py.y}, grid);
    text(img, tick(vx), {px.x - 14, f.bottom + 16}, 0.4);
    text(img, tick(vy), {4, py.y + 4}, 0.4);
  }
  cv::rectangle(img, {f.left, f.top}, {f.right, f.bottom}, ink);
  text(img, plot.title, {f.left, 22}, 0.55);
  text(img, plot.x_label, {(f.left + f.right) / 2 - 40, f.bottom + 36});
  text(img, plot.y_label, {f.left + 6, f.top + 16});
}

void draw_panel(cv::Mat& img, const LinePlot& plot) {
  const Frame f = frame_for(plot, img.cols, img.rows);
  for (const PlotBand& b : plot.bands) {
    const cv::Point a = f.at(b.x0, f.y.hi), c = f.at(b.x1, f.y.lo);
    cv::rectangle(img, a, c, bgr(b.colour), cv::FILLED);
    text(img, b.label, {a.x + 3, f.top + 32}, 0.4);
  }
  draw_axes(img, plot, f);
  if (plot.level) {
    const int v = f.at(f.x.lo, *plot.level).y;
    for (int u = f.left; u < f.right; u += 12)
      cv::line(img, {u, v}, {std::min(u + 6, f.right), v}, cv::Scalar(40, 40, 200), 1);
    text(img, plot.level_label, {f.left + 8, v - 5}, 0.4);
  }
  int legend_y = f.top + 16;
  for (const PlotSeries& s : plot.series) {
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.x.size(); ++i) pts.push_back(f.at(s.x[i], s.y[i]));
    cv::polylines(img, pts, false, bgr(s.colour), 2, cv::LINE_AA);
    if (s.markers) {
      for (const cv::Point& p : pts) cv::circle(img, p, 4, bgr(s.colour), cv::FILLED, cv::LINE_AA);
    }
    cv::line(img, {f.right - 140, legend_y - 4}, {f.right - 116, legend_y - 4}, bgr(s.colour), 2);
    text(img, s.label, {f.right - 110, legend_y});
    legend_y += 18;
  }
}

}  // namespace

void write_png(const std::string& path, const std::vector<LinePlot>& panels, int width,
               int panel_height) {
  if (panels.empty()) throw std::invalid_argument("plot '" + path + "': no panels");
  cv::Mat img(panel_height * static_cast<int>(panels.size()), width, CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    cv::Mat panel =
        img.rowRange(static_cast<int>(i) * panel_height, static_cast<int>(i + 1) * panel_height);
    draw_panel(panel, panels[i]);
  }
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write the plot '" + path + "'");
}

}  // namespace bimanip::app
