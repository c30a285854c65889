#pragma once
// Plots drawn by Debian's gnuplot (package gnuplot-nox), driven by the command: the caller writes
// a gnuplot script (its data in files beside it, or inline), which is kept next to the PNG so
// that a plot can be restyled or redrawn by hand (`gnuplot FILE.gp`).

#include <string>

namespace bimanip::app {

// The script's first lines: PNG output to `png`, width x height pixels, with the house style.
std::string gnuplot_png_header(const std::string& png, int width, int height);

// Text for a gnuplot string in double quotes: backslashes and quotes escaped.
std::string gnuplot_quote(const std::string& text);

// Writes `script` to `script_path` and runs gnuplot on it (BIMANIP_GNUPLOT, else gnuplot on
// PATH) in the script's directory, so that the script names its files relative to itself.
// Throws std::runtime_error: the script not writable, gnuplot not found ("install Debian's
// gnuplot-nox"), or gnuplot failing, with the last lines it printed.
void run_gnuplot(const std::string& script_path, const std::string& script);

// Throws as run_gnuplot() would if gnuplot cannot be run (before a long computation to plot).
void check_gnuplot();

}  // namespace bimanip::app
