#include "commands/plot.hpp"

#include <filesystem>
#include <optional>

#include "commands/failure.hpp"
#include "io/folder_lock.hpp"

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
  // One pdw at a time writes the folder (io::FolderInUse); a folder that is not there has nothing
  // to plot, and plot_directory says so rather than the lock making it.
  std::optional<io::FolderLock> lock;
  if (std::filesystem::is_directory(r.dir)) lock.emplace(r.dir);
  try {
    return plot::plot_directory(r.dir, options);
  } catch (const plot::NothingToPlot& e) {
    unsuccessful(e.what());
  }
}

}  // namespace pdw::commands
