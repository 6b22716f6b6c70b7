#include "commands/plot.hpp"

#include "commands/failure.hpp"

namespace pdw::commands {

plot::PlotResult plot_outputs(const PlotRequest& r) {
  plot::PlotOptions options;
  try {
    options.figure.formats = plot::parse_formats(r.formats);
    options.figure.size = plot::parse_size(r.size);
  } catch (const plot::OptionError& e) {
    bad_request(message_of(e));
  }
  options.runner.gnuplot = r.gnuplot;
  try {
    return plot::plot_directory(r.dir, options);
  } catch (const plot::NothingToPlot& e) {
    unsuccessful(e.what());
  }
}

}  // namespace pdw::commands
