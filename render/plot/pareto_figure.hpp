#pragma once
// The figure of a two-objective search (`pdw pareto`, search/mass_pareto.hpp): every feasible
// evaluation as a grey dot, the non-dominated front as a line through its points, its two end
// points marked; both objectives minimised.  From plain numbers.

#include <string>
#include <vector>

#include "render/plot/figure.hpp"

namespace pdw::plot {

struct ParetoData {
  std::string x_label, y_label;
  std::vector<double> x, y;              // every feasible evaluation
  std::vector<double> front_x, front_y;  // the front, by x up
};

// Throws std::invalid_argument when the front is empty or a pair of columns differ in length.
Figure pareto_figure(const std::string& name, const ParetoData& data, const FigureOptions& options);

}  // namespace pdw::plot
