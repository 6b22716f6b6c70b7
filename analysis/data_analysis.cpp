#include "analysis/data_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/periodicity.hpp"
#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string data_shown(double v) { return significant_text(v, 4); }

// The noise floor, and the k it is at: the shortest k whose scatter is within 1.5x the least.
std::pair<double, int> estimate_noise_floor(const std::vector<Eigen::VectorXd>& x, int max_period) {
  const auto s = phase_scatter(x, max_period);
  const double least = *std::min_element(s.begin(), s.end());
  for (int k = 1; k <= static_cast<int>(s.size()); ++k)
    if (s[k - 1] <= 1.5 * least) return {s[k - 1], k};
  return {least, 1};
}

// Stability from the bootstrap interval of the largest modulus, as the verdict reads it.
void judge_estimated_stability(DataAnalysis& d) {
  auto& g = d.gait;
  if (d.multipliers_from_transient) return;  // analyse_gait judged it from the same estimate
  const auto& f = d.multipliers;
  g.estimated_multipliers = f.estimate;
  g.stability_known = false;
  g.stable = false;
  g.max_floquet_modulus = f.estimate.max_modulus;
  g.inconsistency.clear();
  if (!f.estimate.ok) return;
  if (f.max_modulus_high < 1.0) {
    g.stability_known = true;
    g.stable = true;
  } else if (f.max_modulus_low >= 1.0) {
    g.stability_known = true;
  }
}

void add_estimate_reasons(DataAnalysis& d) {
  const auto& f = d.multipliers;
  auto& reasons = d.verdict.reasons;
  if (d.gait.outcome != GaitOutcome::periodic) return;
  if (d.multipliers_from_transient) {
    reasons.push_back("multipliers estimated from the decay of the transient (" +
                      std::to_string(d.transient_multipliers.samples) + " stride pairs; " + f.estimate.failure +
                      ", as noise-free data that converge do): no bootstrap interval");
    return;
  }
  if (!f.estimate.ok) {
    reasons.push_back("no multipliers estimated: " + f.estimate.failure);
    return;
  }
  const std::string interval = std::string("[").append(data_shown(f.max_modulus_low)).append(", ").append(data_shown(f.max_modulus_high)).append("]");
  reasons.push_back("multipliers estimated by least squares from " + std::to_string(f.estimate.samples) +
                    " stride pairs: max |lambda| = " + data_shown(f.estimate.max_modulus) + ", " +
                    data_shown(100 * f.confidence) + " % bootstrap interval " + interval);
  if (f.max_modulus_low < 1.0 && f.max_modulus_high >= 1.0)
    reasons.push_back("stability unknown: the interval " + interval + " contains 1");
  if (!f.bias_warning.empty()) reasons.push_back("warning: " + f.bias_warning);
}

}  // namespace

std::vector<double> phase_scatter(const std::vector<Eigen::VectorXd>& x, int max_period) {
  std::vector<double> out;
  const int n = static_cast<int>(x.size());
  for (int k = 1; k <= max_period; ++k) {
    const int tail = std::max(n / 4, 4 * k);
    if (tail > n || x.empty()) {
      out.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    const auto dim = x.front().size();
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(dim, k);
    Eigen::VectorXi count = Eigen::VectorXi::Zero(k);
    for (int i = n - tail; i < n; ++i) {
      mean.col(i % k) += x[i];
      ++count(i % k);
    }
    for (int p = 0; p < k; ++p) mean.col(p) /= count(p);
    Eigen::VectorXd square = Eigen::VectorXd::Zero(dim);
    for (int i = n - tail; i < n; ++i) square += (x[i] - mean.col(i % k)).array().square().matrix();
    out.push_back(std::sqrt(square.maxCoeff() / tail));
  }
  return out;
}

int sections_needed(const GaitSeries& series, const DataAnalysisSettings& settings) {
  const auto dim = series.sections.empty() ? 0 : series.sections.front().size();
  return settings.fit.pairs_per_dimension * static_cast<int>(dim) + 1;
}

DataAnalysis analyse_sections(const GaitSeries& series, const DataAnalysisSettings& settings) {
  check_consistent(series);
  if (!(settings.noise_factor >= 1))
    throw std::invalid_argument("data analysis settings: noise_factor = " + data_shown(settings.noise_factor) +
                                ", expected >= 1");
  if (settings.tolerance && !(*settings.tolerance > 0))
    throw std::invalid_argument("data analysis settings: tolerance = " + data_shown(*settings.tolerance) +
                                ", expected > 0");
  DataAnalysis d;
  AnalysisSettings s = settings.gait;
  std::tie(d.noise_floor, d.noise_floor_period) = estimate_noise_floor(series.sections, s.max_period);
  d.tolerance_from_data = !settings.tolerance;
  if (settings.tolerance) {
    s.periodicity_tolerance = s.transient_tolerance = *settings.tolerance;
  } else {
    // Rounding of the largest coordinate, so that exact (noise-free) sections get a tolerance too.
    double scale = 0.0;
    for (const auto& x : series.sections) scale = std::max(scale, x.lpNorm<Eigen::Infinity>());
    const double floor = std::max(d.noise_floor, 1e-14 * std::max(scale, 1.0));
    s.periodicity_tolerance = s.transient_tolerance = settings.noise_factor * floor;
  }
  d.gait = analyse_gait(series, nullptr, s);
  for (auto [factor, period] : {std::pair{0.5, &d.period_at_half_tolerance}, std::pair{2.0, &d.period_at_double_tolerance}}) {
    AnalysisSettings t = s;
    t.periodicity_tolerance *= factor;
    *period = series.fell ? 0 : detect_period(series.sections, t);
  }
  d.gait.noise_floor = d.noise_floor;
  if (d.gait.outcome == GaitOutcome::periodic)
    d.multipliers = fit_stationary_multipliers(series.sections, d.gait.transient_steps, d.gait.period, settings.fit);
  d.transient_multipliers = d.gait.estimated_multipliers;
  d.multipliers_from_transient = d.gait.outcome == GaitOutcome::periodic && !d.multipliers.estimate.ok &&
                                 d.transient_multipliers.ok && d.gait.transient_steps > 0;
  if (d.gait.outcome != GaitOutcome::periodic)
    d.multipliers.estimate.failure = "the gait is not periodic";
  judge_estimated_stability(d);
  d.verdict = judge(d.gait);
  add_estimate_reasons(d);
  // Below the noise, half the tolerance may find no period at all: that is no contradiction.
  const bool half_differs = d.period_at_half_tolerance != 0 && d.period_at_half_tolerance != d.gait.period;
  if (half_differs || d.period_at_double_tolerance != d.gait.period) {
    d.verdict.stable = false;  // periodic_and_stable() is false: the period is the tolerance's, not the data's
    d.verdict.reasons.push_back("the period depends on the tolerance: " + std::to_string(d.period_at_half_tolerance) +
                                " at " + data_shown(0.5 * s.periodicity_tolerance) + ", " + std::to_string(d.gait.period) + " at " +
                                data_shown(s.periodicity_tolerance) + ", " + std::to_string(d.period_at_double_tolerance) + " at " +
                                data_shown(2 * s.periodicity_tolerance) + " (0: none)");
  }
  return d;
}

}  // namespace pdw::analysis
