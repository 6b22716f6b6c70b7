#include "analysis/verdict.hpp"
#include "analysis/periodicity.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

std::string shown(double v) { return significant_text(v, 4); }

std::string multiplier_text(std::complex<double> v) {
  std::ostringstream s;
  s.precision(4);
  s << v.real();
  if (std::abs(v.imag()) > 0) s << (v.imag() > 0 ? " + " : " - ") << std::abs(v.imag()) << "i";
  s << " (|lambda| = " << std::abs(v) << ")";
  return s.str();
}

void add_period_reasons(const GaitAnalysis& r, std::vector<std::string>& reasons) {
  const auto& s = r.settings;
  if (r.outcome == GaitOutcome::not_periodic) {
    const int best = nearest_period(r.tail_spreads);
    reasons.push_back("not periodic: no k <= " + std::to_string(s.max_period) + " with |x(n+k) - x(n)| <= " +
                      shown(s.periodicity_tolerance) + " over the last max(" + std::to_string(s.tail_steps) +
                      ", 2k) steps (smallest spread " + shown(r.tail_spreads[best - 1]) + " at k = " +
                      std::to_string(best) + ", noise floor " + shown(r.noise_floor) + ")");
    return;
  }
  reasons.push_back("periodic: period " + std::to_string(r.period) + " after a transient of " +
                    std::to_string(r.transient_steps) + " steps (noise floor " + shown(r.noise_floor) + ")");
  if (r.period > 1)
    reasons.push_back("period " + std::to_string(r.period) + ": the steps repeat only every " +
                      std::to_string(r.period) + ", |x(n+1) - x(n)| = " + shown(r.tail_spreads[0]) +
                      " over the tail");
}

std::string unreliable_reason(const JacobianCheck& c) {
  return "multipliers unreliable, no stability verdict: " + c.detail() +
         (c.failure.empty() ? ": the finite-difference step is too large for the stride map's linear range; analyse with a "
                              "smaller one"
                            : "");
}

void add_stability_reasons(const GaitAnalysis& r, std::vector<std::string>& reasons) {
  if (r.fixed_point && !r.fixed_point->converged)
    reasons.push_back("fixed point not found: " + r.fixed_point->failure);
  if (r.multipliers && !r.multipliers->ok) reasons.push_back("multipliers: " + r.multipliers->failure);
  if (!r.multipliers_reliable()) {
    reasons.push_back(unreliable_reason(*r.jacobian_check));
    return;
  }
  if (!r.inconsistency.empty()) {
    reasons.push_back("inconsistent, no stability verdict: " + r.inconsistency);
    return;
  }
  if (!r.stability_known) {
    reasons.push_back("stability unknown: no stride map to linearise and no transient to fit (" +
                      r.estimated_multipliers.failure + ")");
    return;
  }
  const bool from_map = r.multipliers && r.multipliers->ok;
  const auto& values = from_map ? r.multipliers->values : r.estimated_multipliers.values;
  const std::string source = from_map ? "Floquet multiplier" : "estimated multiplier (least squares)";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (from_map && r.multipliers->pinned[i]) continue;
    if (std::abs(values[i]) >= 1.0) reasons.push_back("unstable: " + source + " " + multiplier_text(values[i]));
  }
  if (r.stable)
    reasons.push_back("stable: largest " + source + " modulus " + shown(r.max_floquet_modulus) + " < 1");
  if (from_map && r.multipliers->pinned_count() > 0)
    reasons.push_back(std::to_string(r.multipliers->pinned_count()) +
                      " multiplier(s) pinned at 0 by the section's constraints, left out");
}

}  // namespace

std::string PeriodicityVerdict::explanation() const {
  std::string text;
  for (const auto& reason : reasons) text += (text.empty() ? "" : "; ") + reason;
  return text;
}

// A nearly periodic walk's orbit, found by Newton at its nearest period: reported beside the
// walk's wander, never as the walk's verdict.
void add_orbit_reasons(const GaitAnalysis& r, std::vector<std::string>& reasons) {
  const std::string k = std::to_string(r.orbit_period);
  std::string text = "nearly periodic: the spread at k = " + k + " is within " + shown(r.settings.near_periodic_factor) +
                     "x the tolerance, so Newton ran on P^" + k + " from the last state: ";
  if (!r.fixed_point->converged) {
    reasons.push_back(text + "no orbit found (" + r.fixed_point->failure + ")");
    return;
  }
  text += "an orbit of period " + k + " exists, |P^" + k + "(x) - x| = " + shown(r.fixed_point->residual);
  if (r.multipliers && r.multipliers->ok && !r.multipliers_reliable())
    text += "; " + unreliable_reason(*r.jacobian_check);
  else if (r.multipliers && r.multipliers->ok)
    text += ", largest Floquet multiplier modulus " + shown(r.multipliers->max_modulus) +
            (r.multipliers->stable ? " (a stable orbit the walk wanders around)" : " (an unstable orbit)");
  reasons.push_back(text);
}

PeriodicityVerdict judge(const GaitAnalysis& r) {
  PeriodicityVerdict v;
  v.outcome = r.outcome;
  v.period = r.period;
  v.max_floquet_modulus = r.max_floquet_modulus;
  v.stable = r.outcome == GaitOutcome::periodic && r.stability_known && r.stable && r.inconsistency.empty();
  if (r.outcome == GaitOutcome::fell) {
    std::string ended = r.series.ended;  // "blew_up" reads "blew up"
    std::replace(ended.begin(), ended.end(), '_', ' ');
    v.reasons.push_back(ended + " during step " + std::to_string(r.series.steps() + 1) + " (after " +
                        std::to_string(r.series.steps()) + " complete steps): " + r.series.failure);
    return v;
  }
  add_period_reasons(r, v.reasons);
  if (r.outcome == GaitOutcome::periodic) add_stability_reasons(r, v.reasons);
  if (r.near_periodic && r.fixed_point) add_orbit_reasons(r, v.reasons);
  return v;
}

PeriodicityVerdict periodicity_verdict(const GaitSeries& series, const StrideMap* map,
                                       const AnalysisSettings& settings) {
  return judge(analyse_gait(series, map, settings));
}

}  // namespace pdw::analysis
