// `pdw plot DIR [--format png,svg] [--size WxH]`: draws every gnuplot figure that the outputs in
// DIR call for (render/plot/plot_directory.hpp) and lists what it drew, skipped and warned about.
#include "app/command_registry.hpp"
#include "app/terminal.hpp"
#include "render/plot/plot_directory.hpp"

namespace {

using pdw::app::CommandFailed;

struct Args {
  std::string dir, formats = "png,svg", size = "800x600", gnuplot = "gnuplot";
};

void run(const Args& a) {
  pdw::plot::PlotOptions options;
  try {
    options.figure.formats = pdw::plot::parse_formats(a.formats);
    options.figure.size = pdw::plot::parse_size(a.size);
  } catch (const pdw::plot::OptionError& e) {
    throw CommandFailed(e.what(), 2);
  }
  options.runner.gnuplot = a.gnuplot;
  pdw::plot::PlotResult report;
  try {
    report = pdw::plot::plot_directory(a.dir, options);
  } catch (const pdw::plot::NothingToPlot& e) {
    throw CommandFailed(e.what(), 1);
  } catch (const pdw::plot::GnuplotMissing& e) {
    throw CommandFailed(e.what(), 3);
  }
  std::cout << "drew " << report.drawn.size() << " figure" << (report.drawn.size() == 1 ? "" : "s") << " in "
            << report.figures_dir.string() << " (" << a.formats << ", " << a.size << "):\n"
            << report.listing();
  pdw::app::print_warnings("", report.warnings);
  if (report.failures.empty()) return;
  for (const auto& f : report.failures) std::cerr << "failed: " << f << "\n";
  throw CommandFailed(std::to_string(report.failures.size()) + " figure(s) failed", 1);
}

void add(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("plot", "Draw the gnuplot figures (PNG, SVG, .gp, .dat) for the outputs found in DIR");
  cmd->add_option("DIR", a->dir, "Folder with the outputs of pdw evolve / simulate / analyse; figures go to DIR/figures")->required();
  cmd->add_option("--format", a->formats, "Image formats, comma separated: png, svg")->capture_default_str();
  cmd->add_option("--size", a->size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--gnuplot", a->gnuplot, "The gnuplot program to run")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

const pdw::app::CommandRegistration reg{"plot", 60, add};

}  // namespace
