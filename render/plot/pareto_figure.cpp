#include "render/plot/pareto_figure.hpp"

#include <stdexcept>

#include "render/plot/figure_builder.hpp"
#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {

Figure pareto_figure(const std::string& name, const ParetoData& d, const FigureOptions& options) {
  if (d.x.size() != d.y.size() || d.front_x.size() != d.front_y.size())
    throw std::invalid_argument("pareto figure '" + name + "': x and y differ in length");
  if (d.front_x.empty()) throw std::invalid_argument("pareto figure '" + name + "': no front to draw");
  FigureBuilder b(name, "Pareto front: " + d.y_label + " against " + d.x_label, options);
  b.title("Pareto front: " + d.y_label + " against " + d.x_label);
  b.xlabel(d.x_label);
  b.ylabel(d.y_label);
  b.command("set grid");
  b.command("set key top right opaque box");
  if (!d.x.empty()) {
    const int all = b.add_block("every feasible evaluation: x y", {d.x, d.y});
    b.plot("data " + index(all) + " using 1:2 with points pointtype 7 pointsize 0.4 linecolor rgb '#bbbbbb' title " +
           single_quoted("feasible walkers (" + std::to_string(d.x.size()) + ")"));
  }
  const int front = b.add_block("the front: x y", {d.front_x, d.front_y});
  b.plot("data " + index(front) + " using 1:2 with linespoints pointtype 7 pointsize 0.9 linewidth 2 linecolor rgb '#3182bd' title " +
         single_quoted("non-dominated (" + std::to_string(d.front_x.size()) + ")"));
  const int ends = b.add_block("the front's end points: x y", {{d.front_x.front(), d.front_x.back()}, {d.front_y.front(), d.front_y.back()}});
  b.plot("data " + index(ends) + " using 1:2 with points pointtype 6 pointsize 2.2 linewidth 2 linecolor rgb '#e6550d' title " +
         single_quoted("end points"));
  return b.finish();
}

}  // namespace pdw::plot
