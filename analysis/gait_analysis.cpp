#include "analysis/gait_analysis.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/energetics.hpp"
#include "analysis/periodicity.hpp"
#include "core/number_text.hpp"

namespace pdw::analysis {

const char* to_string(GaitOutcome outcome) {
  switch (outcome) {
    case GaitOutcome::fell: return "fell";
    case GaitOutcome::not_periodic: return "not_periodic";
    case GaitOutcome::periodic: return "periodic";
  }
  return "?";
}

namespace {

std::string number(double v) { return significant_text(v, 4); }

void judge_stability(GaitAnalysis& r) {
  const bool from_map = r.multipliers && r.multipliers->ok;
  if (from_map) {
    r.stability_known = true;
    r.stable = r.multipliers->stable;
    r.max_floquet_modulus = r.multipliers->max_modulus;
    // Multipliers that move with the difference step say nothing about stability.
    if (!r.multipliers_reliable()) {
      r.stability_known = false;
      r.stable = false;
      return;
    }
  } else if (r.estimated_multipliers.ok) {
    r.stability_known = true;
    r.max_floquet_modulus = r.estimated_multipliers.max_modulus;
    r.stable = r.max_floquet_modulus < 1.0;
  }
  // A free walk that came from off its orbit and settled onto it did so along directions whose
  // multipliers are inside the unit circle: a multiplier outside contradicts it (a walk that
  // started on the orbit, transient 0, shows no convergence and contradicts nothing).
  if (r.outcome != GaitOutcome::periodic || r.transient_steps < 1 || !r.stability_known || r.stable) return;
  const int k = r.period;
  r.inconsistency = "the free walk converged to period " + std::to_string(k) + " after " +
                    std::to_string(r.transient_steps) + " steps (|x(n+" + std::to_string(k) + ") - x(n)| <= " +
                    number(r.tail_spreads[k - 1]) + " over its tail, tolerance " +
                    number(r.settings.periodicity_tolerance) + ") but the largest " +
                    (from_map ? "Floquet multiplier (finite-difference step " + number(r.settings.finite_difference_step) + ")"
                              : std::string("least-squares multiplier")) +
                    " has |lambda| = " + number(r.max_floquet_modulus) +
                    " >= 1: the multipliers (or the period) are artefacts of the numerical settings, or the walk "
                    "has not yet left a saddle";
  r.stability_known = false;
  r.stable = false;
}

// The period Newton is run at: the gait's, or for a gait that misses the tolerance by less than
// near_periodic_factor, the smallest k that does (as the period is the smallest k within the
// tolerance); 0 for none.
int orbit_period(const GaitAnalysis& r) {
  if (r.outcome == GaitOutcome::fell) return 0;
  if (r.period > 0) return r.period;
  const double near = r.settings.near_periodic_factor * r.settings.periodicity_tolerance;
  for (int k = 1; k <= static_cast<int>(r.tail_spreads.size()); ++k)
    if (r.tail_spreads[k - 1] <= near) return k;
  return 0;
}

void add_energetics(GaitAnalysis& r) {
  const auto& s = r.series;
  const int first = r.period > 0 ? r.transient_steps : 0;
  const int last = s.steps();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.cost_of_transport = specific_cost_of_transport(s.energy_lost, s.step_lengths, s.mass, s.gravity,
                                                   first, last);
  r.mean_energy_lost_per_step = nan;
  r.speed = nan;
  if (last > first && static_cast<int>(s.step_lengths.size()) >= last) {
    double distance = 0.0, time = 0.0;
    for (int n = first; n < last; ++n) {
      distance += s.step_lengths[n];
      time += s.step_periods[n];
    }
    if (time > 0.0) r.speed = distance / time;
  }
  if (last > first && static_cast<int>(s.energy_lost.size()) >= last) {
    double sum = 0.0;
    for (int n = first; n < last; ++n) sum += s.energy_lost[n];
    r.mean_energy_lost_per_step = sum / (last - first);
  }
}

}  // namespace

GaitAnalysis analyse_gait(const GaitSeries& series, const StrideMap* map, const AnalysisSettings& settings,
                        const StrideMap* differentiated) {
  validate(settings);
  check_consistent(series);
  GaitAnalysis r;
  r.settings = settings;
  r.series = series;
  const auto& x = series.sections;
  for (int k = 1; k <= settings.max_period; ++k)
    r.tail_spreads.push_back(tail_spread(x, k, tail_comparisons(k, settings)));
  r.period = series.fell ? 0 : detect_period(x, settings);
  r.outcome = series.fell ? GaitOutcome::fell
              : r.period > 0 ? GaitOutcome::periodic
                             : GaitOutcome::not_periodic;
  r.noise_floor = noise_floor(x, r.period > 0 ? r.period : nearest_period(r.tail_spreads), settings.tail_steps);
  if (r.period > 0) r.transient_steps = transient_length(x, r.period, settings.transient_tolerance);
  // A walk that never settles is transient throughout: its return-map points are not "converged".
  r.return_map = return_map(series, r.period > 0 ? r.transient_steps : std::numeric_limits<int>::max());

  Eigen::VectorXd reference = x.back();
  r.orbit_period = map ? orbit_period(r) : 0;
  r.near_periodic = r.orbit_period > 0 && r.period == 0;
  if (r.orbit_period > 0) {
    r.fixed_point = find_fixed_point(*map, x.back(), r.orbit_period, settings, differentiated);
    if (r.fixed_point->converged) {
      r.multipliers = floquet_multipliers(r.fixed_point->jacobian, settings);
      reference = r.fixed_point->fixed_point;
      if (settings.check_jacobian && r.fixed_point->jacobian_method == JacobianMethod::finite_differences)
        r.jacobian_check = check_jacobian(*map, *r.fixed_point, r.orbit_period, settings);
    }
  }
  if (map && settings.probe_roughness && !x.empty()) {
    const auto steps = log_spaced_steps(settings.roughness_min_step, settings.roughness_max_step,
                                        settings.roughness_steps_per_decade);
    r.roughness = probe_roughness(*map, r.fixed_point && r.fixed_point->converged ? reference : x.back(), 1, steps);
  }
  if (r.period > 0)
    r.estimated_multipliers = estimate_multipliers(x, r.period, reference, r.noise_floor, settings);
  judge_stability(r);
  add_energetics(r);
  return r;
}

}  // namespace pdw::analysis
