#include "render/plot/frontier_figures.hpp"

#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {

Figure frontier_figure(const std::string& name, const std::vector<FrontierPoint>& points, const FigureOptions& options) {
  if (points.empty()) throw std::invalid_argument("frontier figure '" + name + "': no slope is reached by any walker");
  FigureBuilder b(name, "frontier: the best max |lambda| reached from the start at each slope", options);
  b.title("Frontier: the most stable gait reached from the start at each slope");
  b.xlabel("slope (rad)");
  b.ylabel("max |multiplier| of the best walker");
  b.command("set grid");
  b.command("set yrange [0:1.05]");
  b.command("set key bottom left");
  std::vector<double> x, y;
  for (const auto& p : points) {
    x.push_back(p.slope);
    y.push_back(p.max_multiplier);
  }
  const int block = b.add_block("slope max_multiplier", {x, y});
  b.plot("data " + index(block) + " using 1:2 with linespoints pointtype 7 pointsize 0.8 linecolor rgb '#3182bd' title " +
         single_quoted("best walker reached from its start"));
  b.plot("1 with lines dashtype 2 linecolor rgb '#b2182b' title " + single_quoted("|multiplier| = 1"));
  return b.finish();
}

Figure convergence_figure(const std::string& name, const std::vector<ConvergenceLine>& lines, const FigureOptions& options) {
  FigureBuilder b(name, "convergence of every start: best score against evaluations", options);
  b.title("Convergence of every start");
  b.xlabel("evaluations");
  b.ylabel("best score (frontier slope, rad; below 0: no slope reached)");
  b.command("set grid");
  b.command("set key off");
  bool drawn = false;
  for (const auto& l : lines) {
    if (l.evaluations.empty()) continue;
    const int block = b.add_block("evaluations best_score", {l.evaluations, l.best_score});
    b.plot("data " + index(block) + " using 1:2 with steps linewidth 1 linecolor rgb '#6baed6' notitle");
    drawn = true;
  }
  if (!drawn) throw std::invalid_argument("convergence figure '" + name + "': no start has a point");
  return b.finish();
}

}  // namespace pdw::plot
