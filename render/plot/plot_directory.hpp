#pragma once
// `pdw plot DIR` as one call: reads the outputs of evolve / simulate / analyse / sweep found in
// DIR (gait.json, return_map.csv, trajectory.csv, events.csv, evolution.csv, sweep.json), draws every figure
// they call for into DIR/figures (NAME.dat, NAME.gp, NAME.png, NAME.svg) and says what it drew.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/plot/figure.hpp"
#include "render/plot/gnuplot_runner.hpp"

namespace pdw::plot {

// DIR holds none of the inputs (or does not exist): nothing to draw.
struct NothingToPlot : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PlotOptions {
  FigureOptions figure;
  RunnerOptions runner;
  std::filesystem::path figures_dir;  // empty: DIR/figures
};

struct PlotResult {
  std::filesystem::path figures_dir;
  std::vector<DrawnFigure> drawn;
  std::vector<std::string> skipped;   // figures whose inputs are absent, and why
  std::vector<std::string> warnings;  // curves left out; gnuplot's stderr on success
  std::vector<std::string> failures;  // figures that failed, and why (the others are still drawn)
  // Every file written: per figure its .dat, .gp and images, in drawing order.
  std::vector<std::filesystem::path> written_files() const;
  // For the terminal: a line per figure drawn ("  NAME  NAME.png  NAME.svg  NAME.gp  (0.012 s)"),
  // then one per figure skipped ("skipped: WHY").
  std::string listing() const;
};

// The input files plot_directory looks for, in this order.
const std::vector<std::string>& plot_input_names();

// Throws NothingToPlot when DIR holds none of plot_input_names(); GnuplotMissing when gnuplot
// cannot start.  A figure that fails (malformed input, naming file, line and column; gnuplot's
// error; a file that cannot be written) is listed in `failures` with its error and the rest are
// drawn: callers should treat a non-empty `failures` as an error.
PlotResult plot_directory(const std::filesystem::path& dir, const PlotOptions& options = {});

}  // namespace pdw::plot
