#include "evolve/walk_period.hpp"

#include "analysis/periodicity.hpp"

namespace pdw::evolve {

double last_section_spread(const analysis::GaitSeries& walk, int k) { return analysis::tail_spread(walk.sections, k, 1); }

int closest_lag(const analysis::GaitSeries& walk, int max_period) {
  int best = 1;
  for (int k = 2; k <= max_period; ++k)
    if (last_section_spread(walk, k) < last_section_spread(walk, best)) best = k;
  return best;
}

std::vector<int> walk_periods(const analysis::GaitSeries& walk, int max_period, double tolerance, PeriodRule rule) {
  std::vector<double> spread;
  for (int k = 1; k <= max_period; ++k)
    spread.push_back(rule == PeriodRule::closest_lag ? last_section_spread(walk, k) : analysis::tail_spread(walk.sections, k, k));
  const auto closest_except = [&](int skip) {
    int best = 0;
    for (int k = 1; k <= max_period; ++k)
      if (k != skip && (best == 0 || spread[k - 1] < spread[best - 1])) best = k;
    return best;
  };
  int first = 0;
  if (rule == PeriodRule::smallest_repeat)
    for (int k = 1; k <= max_period && first == 0; ++k)
      if (spread[k - 1] <= tolerance) first = k;
  if (first == 0) first = closest_except(0);
  std::vector<int> periods{first};
  if (const int second = closest_except(first); second != 0) periods.push_back(second);
  return periods;
}

int reduced_period(const std::vector<Eigen::VectorXd>& points, int k, double tolerance) {
  for (int d = 1; d < k; ++d)
    if (k % d == 0 && static_cast<int>(points.size()) == k && (points[d] - points[0]).cwiseAbs().maxCoeff() <= tolerance)
      return d;
  return k;
}

}  // namespace pdw::evolve
