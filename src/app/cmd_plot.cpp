// `pdw plot DIR [--format png,svg] [--size WxH]`: draws every gnuplot figure that the outputs in
// DIR call for (commands::plot_outputs) and lists what it drew, skipped and warned about.
#include "app/command_registry.hpp"
#include "app/field_flags.hpp"
#include "app/terminal.hpp"
#include "commands/plot.hpp"

namespace {

using pdw::app::CommandFailed;

void run_plot(const pdw::commands::PlotRequest& request) {
  pdw::plot::PlotResult report;
  try {
    report = pdw::commands::plot_outputs(request);
  } catch (const pdw::plot::GnuplotMissing& e) {
    throw CommandFailed(e.what(), 3);
  }
  std::cout << "drew " << report.drawn.size() << " figure" << (report.drawn.size() == 1 ? "" : "s") << " in "
            << report.figures_dir.string() << " (" << request.formats << ", " << request.size << "):\n"
            << report.listing();
  pdw::app::print_warnings("", report.warnings);
  if (report.failures.empty()) return;
  for (const auto& f : report.failures) std::cerr << "failed: " << f << "\n";
  throw CommandFailed(std::to_string(report.failures.size()) + " figure(s) failed", 1);
}

void add_plot(CLI::App& app) {
  auto a = std::make_shared<pdw::commands::PlotRequest>();
  auto* cmd = app.add_subcommand("plot", "Draw the gnuplot figures (PNG, SVG, .gp, .dat) for the outputs found in DIR");
  cmd->add_option("DIR", a->dir, "Folder with the outputs of pdw evolve / simulate / analyse; figures go to DIR/figures")->required();
  cmd->add_option("--format", a->formats, "Image formats, comma separated: png, svg")->capture_default_str();
  pdw::app::flag_sets_field(*cmd, "--format", "formats");
  cmd->add_option("--size", a->size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--gnuplot", a->gnuplot, "The gnuplot program to run")->capture_default_str();
  cmd->callback([a] { run_plot(*a); });
}

const pdw::app::CommandRegistration plot_registration{"plot", 60, add_plot};

}  // namespace
