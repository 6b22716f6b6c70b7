#include "analysis/periodicity.hpp"

#include <algorithm>
#include <limits>

namespace pdw::analysis {

std::vector<double> k_step_differences(const std::vector<Eigen::VectorXd>& x, int k) {
  std::vector<double> d;
  for (std::size_t n = 0; n + k < x.size(); ++n)
    d.push_back((x[n + k] - x[n]).lpNorm<Eigen::Infinity>());
  return d;
}

double tail_spread(const std::vector<Eigen::VectorXd>& x, int k, int tail) {
  const auto d = k_step_differences(x, k);
  if (tail < 1 || static_cast<int>(d.size()) < tail) return std::numeric_limits<double>::infinity();
  return *std::max_element(d.end() - tail, d.end());
}

int tail_comparisons(int k, const AnalysisSettings& settings) { return std::max(settings.tail_steps, 2 * k); }

int detect_period(const std::vector<Eigen::VectorXd>& x, const AnalysisSettings& settings) {
  for (int k = 1; k <= settings.max_period; ++k)
    if (tail_spread(x, k, tail_comparisons(k, settings)) <= settings.periodicity_tolerance) return k;
  return 0;
}

int nearest_period(const std::vector<double>& tail_spreads) {
  int best = 1;
  for (int k = 2; k <= static_cast<int>(tail_spreads.size()); ++k)
    if (tail_spreads[k - 1] < tail_spreads[best - 1]) best = k;
  return best;
}

int transient_length(const std::vector<Eigen::VectorXd>& x, int period, double tolerance) {
  if (period < 1 || x.empty()) return -1;
  const int last = static_cast<int>(x.size()) - 1;
  int transient = 0;
  for (int n = 0; n <= last; ++n) {
    const int reference = n + period * ((last - n) / period);  // last state of the same phase
    if ((x[n] - x[reference]).lpNorm<Eigen::Infinity>() > tolerance) transient = n + 1;
  }
  return transient;
}

double noise_floor(const std::vector<Eigen::VectorXd>& x, int period, int tail) {
  auto d = k_step_differences(x, std::max(period, 1));
  if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto count = std::min<std::size_t>(std::max(tail, 1), d.size());
  std::vector<double> last(d.end() - count, d.end());
  std::nth_element(last.begin(), last.begin() + last.size() / 2, last.end());
  return last[last.size() / 2];
}

}  // namespace pdw::analysis
