#include "app/gnuplot.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/child_process.hpp"

namespace bimanip::app {
namespace {

const ExternalProgram kGnuplot{"gnuplot", "BIMANIP_GNUPLOT", "gnuplot-nox"};

}  // namespace

std::string gnuplot_png_header(const std::string& png, int width, int height) {
  return fmt::format(
      "set terminal pngcairo size {},{} font 'Sans,10' noenhanced\n"
      "set output \"{}\"\n"
      "set grid lc rgb '#dddddd'\n"
      "set key top left opaque\n",
      width, height, gnuplot_quote(png));
}

std::string gnuplot_quote(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out;
}

void run_gnuplot(const std::string& script_path, const std::string& script) {
  {
    std::ofstream out(script_path);
    if (!(out << script) || !out.flush())
      throw std::runtime_error("cannot write the gnuplot script '" + script_path + "'");
  }
  const std::filesystem::path path(script_path);
  ChildProcess gnuplot(kGnuplot, {path.filename().string()}, false,
                       path.has_parent_path() ? path.parent_path().string() : std::string());
  if (const std::string failed = gnuplot.wait(); !failed.empty())
    throw std::runtime_error("plot '" + script_path + "': " + failed);
}

void check_gnuplot() {
  ChildProcess gnuplot(kGnuplot, {"--version"}, false);
  if (const std::string failed = gnuplot.wait(); !failed.empty())
    throw std::runtime_error("cannot run gnuplot: " + failed);
}

}  // namespace bimanip::app
