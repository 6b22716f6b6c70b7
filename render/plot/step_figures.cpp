#include "render/plot/step_figures.hpp"

#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {

Figure step_series_figure(const std::string& name, const StepSeries& series,
                          const FigureOptions& options) {
  if (series.values.empty()) throw std::invalid_argument("step figure '" + name + "': no steps");
  FigureBuilder b(name, series.quantity + " against step number", options);
  std::string title = series.quantity + " against step number";
  if (!title.empty() && title[0] >= 'a' && title[0] <= 'z') title[0] = static_cast<char>(title[0] - 'a' + 'A');
  b.title(title);
  b.xlabel("step number");
  b.ylabel(series.unit.empty() ? series.quantity : series.quantity + " (" + series.unit + ")");
  b.command("unset key");  // one curve, named by the y label
  b.command("set autoscale xfix");
  b.command("set offsets graph 0.02, graph 0.02, graph 0.1, graph 0.05");
  std::vector<double> steps;
  for (std::size_t k = 0; k < series.values.size(); ++k) steps.push_back(static_cast<double>(k + 1));
  if (series.values.size() <= 10) b.command("set xtics 1");  // whole step numbers only
  const int block = b.add_block("step " + series.quantity, {steps, series.values});
  if (series.transient_steps && *series.transient_steps > 0) {
    const double at = *series.transient_steps + 0.5;
    b.command("set arrow 1 from " + number(at) + ", graph 0 to " + number(at) +
              ", graph 1 nohead dashtype 2 linecolor rgb '#e6550d'");
    b.command("set label 1 " + single_quoted("end of transient (" + std::to_string(*series.transient_steps) +
                                      " steps)") +
              " at " + number(at) + ", graph 0.95 offset 0.5,0 textcolor rgb '#e6550d'");
  }
  b.plot("data " + index(block) +
         " using 1:2 with linespoints pointtype 7 pointsize 0.6 linecolor rgb '#3182bd' title " +
         single_quoted(series.quantity));
  return b.finish();
}

}  // namespace pdw::plot
