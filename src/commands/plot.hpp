#pragma once
// `pdw plot` as a function: every gnuplot figure the outputs in a folder call for
// (plot::plot_directory), at the formats and size asked.

#include <string>

#include "render/plot/plot_directory.hpp"

namespace pdw::commands {

struct PlotRequest {
  std::string dir;                 // the folder of pdw evolve / simulate / analyse / sweep outputs
  std::string formats = "png,svg"; // comma separated
  std::string size = "800x600";    // WxH in pixels
  std::string gnuplot = "gnuplot"; // the program to run
};

// What was drawn, skipped and warned about; a figure gnuplot fails on is in `failures`.
// Failure::bad_request for formats or a size that do not parse; Failure::unsuccessful when the
// folder holds nothing to plot.  plot::GnuplotMissing passes through (gnuplot cannot be started),
// and io::FolderInUse when another pdw writes the folder.
plot::PlotResult plot_outputs(const PlotRequest& request);

}  // namespace pdw::commands
