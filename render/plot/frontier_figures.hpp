#pragma once
// The figures of a frontier search (`pdw frontier`, docs/frontier.md), from plain numbers:
//   frontier      the best max |λ| found at each slope of the table (points joined where the
//                 slopes are consecutive), with the unit line |λ| = 1
//   convergence   every start's best score against its evaluations, one line per start

#include <string>
#include <vector>

#include "render/plot/figure.hpp"

namespace pdw::plot {

struct FrontierPoint {
  double slope = 0.0;
  double max_multiplier = 0.0;
};
// Throws std::invalid_argument when there is no point.
Figure frontier_figure(const std::string& name, const std::vector<FrontierPoint>& points, const FigureOptions& options);

struct ConvergenceLine {
  std::vector<double> evaluations, best_score;
};
// Throws std::invalid_argument when no line has a point.
Figure convergence_figure(const std::string& name, const std::vector<ConvergenceLine>& lines, const FigureOptions& options);

}  // namespace pdw::plot
