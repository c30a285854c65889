#pragma once
// Minimal line plots drawn with OpenCV primitives and written as PNG (no plotting library in
// the stack): series against a shared x axis, shaded x bands (phases), a dashed level line.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace bimanip::app {

using Rgb = std::array<int, 3>;

struct PlotSeries {
  std::string label;
  Rgb colour{0, 0, 0};
  std::vector<double> x, y;
  bool markers = false;  // a dot at every point
};

struct PlotBand {
  double x0 = 0, x1 = 0;
  std::string label;
  Rgb colour{230, 230, 230};
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotBand> bands;
  std::optional<double> level;  // dashed horizontal line (a target)
  std::string level_label;
};

// Stacks the panels vertically, each width x panel_height pixels, and writes a PNG; throws
// std::runtime_error naming the path if it cannot be written, std::invalid_argument if a series
// has mismatched x and y or nothing to plot.
void write_png(const std::string& path, const std::vector<LinePlot>& panels, int width = 900,
               int panel_height = 360);

}  // namespace bimanip::app
