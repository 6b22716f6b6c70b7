#include "render/plot/plot_directory.hpp"

#include <fstream>
#include <sstream>

#include "core/number_text.hpp"
#include "render/plot/figure_plan.hpp"
#include "io/output_schema.hpp"

namespace pdw::plot {
namespace {

namespace fs = std::filesystem;
namespace schema = io::schema;

std::optional<SourceText> read_if_present(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read '" + path.string() + "'");
  return SourceText{path.string(), text.str()};
}

}  // namespace

const std::vector<std::string>& plot_input_names() {
  static const std::vector<std::string> names{schema::file::gait_json, schema::file::return_map_csv, schema::file::trajectory_csv,
                                              schema::file::events_csv, schema::file::evolution_csv, schema::file::sweep_json};
  return names;
}

std::vector<fs::path> PlotResult::written_files() const {
  std::vector<fs::path> files;
  for (const auto& d : drawn) {
    files.push_back(d.data);
    files.push_back(d.script);
    files.insert(files.end(), d.images.begin(), d.images.end());
  }
  return files;
}

PlotResult plot_directory(const fs::path& dir, const PlotOptions& options) {
  PlotInputs in;
  in.gait_json = read_if_present(dir / schema::file::gait_json);
  in.return_map_csv = read_if_present(dir / schema::file::return_map_csv);
  in.trajectory_csv = read_if_present(dir / schema::file::trajectory_csv);
  in.events_csv = read_if_present(dir / schema::file::events_csv);
  in.evolution_csv = read_if_present(dir / schema::file::evolution_csv);
  in.sweep_json = read_if_present(dir / schema::file::sweep_json);
  if (!in.gait_json && !in.return_map_csv && !in.trajectory_csv && !in.evolution_csv && !in.sweep_json) {
    std::string list;
    for (const auto& n : plot_input_names()) list += (list.empty() ? "" : ", ") + n;
    throw NothingToPlot("nothing to plot in '" + dir.string() + "': found none of " + list +
                        " (written by pdw evolve, simulate, analyse and sweep)");
  }

  FigurePlan plan = plan_figures(in, options.figure);
  PlotResult report;
  report.figures_dir = options.figures_dir.empty() ? dir / "figures" : options.figures_dir;
  report.skipped = std::move(plan.skipped);
  report.warnings = std::move(plan.warnings);
  report.failures = std::move(plan.failures);
  for (const Figure& figure : plan.figures) {
    DrawnFigure drawn;
    try {
      drawn = draw_figure(figure, report.figures_dir, options.runner);
    } catch (const GnuplotMissing&) {
      throw;
    } catch (const std::exception& e) {  // gnuplot's failure, or a file that cannot be written
      report.failures.push_back(figure.name + ": " + e.what());
      continue;
    }
    if (!drawn.warnings.empty()) {
      report.warnings.push_back("gnuplot on " + drawn.script.string() + ": " + drawn.warnings);
    }
    report.drawn.push_back(std::move(drawn));
  }
  return report;
}

std::string PlotResult::listing() const {
  std::ostringstream s;
  for (const auto& d : drawn) {
    s << "  " << d.name;
    for (const auto& image : d.images) s << "  " << image.filename().string();
    s << "  " << d.script.filename().string() << "  (" << significant_text(d.seconds, 3) << " s)\n";
  }
  for (const auto& why : skipped) s << "skipped: " << why << "\n";
  return s.str();
}

}  // namespace pdw::plot
