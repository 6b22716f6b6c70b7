#include "evolve/stability_fitness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "analysis/periodic_orbit.hpp"
#include "core/number_text.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walk_period.hpp"
#include "evolve/walker_analysis.hpp"
#include "evolve/walker_stride_map.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::evolve {
namespace {

// The exact model's orbit, with its exact Jacobian and the analyser's clean-stride settings.
analysis::PeriodicOrbit exact_orbit_of(const KneedWalker& walker, const Eigen::VectorXd& guess, int k) {
  const analysis::StrideMap map = kneed_section_map(walker), jacobian = kneed_section_jacobian(walker);
  return analysis::periodic_orbit(map, guess, k, analysis::AnalysisSettings{}, &jacobian);
}

// The GaitSeries' word for how a walk ended, as the simulation's outcome.
Outcome outcome_of(const analysis::GaitSeries& walk) {
  if (!walk.fell) return Outcome::walking;
  for (Outcome o : {Outcome::stalled, Outcome::blew_up, Outcome::ode_error})
    if (walk.ended == to_string(o)) return o;
  return Outcome::fell;
}

std::string walk_failure(const char* model, const analysis::GaitSeries& walk) {
  return std::string(model) + " walk from the start ended after " + std::to_string(walk.steps()) + " steps (" +
         walk.failure + ")";
}

}  // namespace

StabilityScore stability_score(const Walker& walker, const SimSettings& sim, const StabilitySettings& settings) {
  StabilityScore s;
  // Rung 1: the ODE walker walks from its start.
  const analysis::GaitSeries ode = walker_gait_series(walker, sim, settings.ode_steps);
  s.ode_steps = ode.steps();
  s.ode_outcome = outcome_of(ode);
  for (int i = 0; i < ode.steps(); ++i) {
    s.ode_time += ode.step_periods[i];
    if (std::isfinite(ode.step_lengths[i])) s.ode_distance += ode.step_lengths[i];
  }
  s.fitness = static_cast<double>(s.ode_steps) / settings.ode_steps;
  if (ode.fell) {
    s.failure = walk_failure("the ODE", ode);
    return s;
  }
  // Rung 2: the exact model walks from the same start.
  KneedWalker k;
  try {
    k = {kneed::mechanism_from_walker(walker), {kneed::initial_state(walker), false}, {}};
  } catch (const std::invalid_argument& e) {
    s.failure = std::string("the exact model cannot start this walker: ") + e.what();
    return s;
  }
  const analysis::GaitSeries walk = kneed_gait_series(k, settings.walk_steps);
  s.steps = walk.steps();
  s.fitness += static_cast<double>(s.steps) / settings.walk_steps;
  if (walk.fell) {
    s.failure = walk_failure("the exact model's", walk);
    return s;
  }
  // Rung 3: the exact model's orbit from where its walk got to, of the walk's own period (the
  // smallest k <= max_period its last sections repeat with; a period-2k gait has an unstable
  // period-k orbit beside it, which is not the walker's gait), else of the next closest; reduced to
  // a divisor's when it is one; the ODE walker's of the same period from where its walk got to; and
  // the two the same.
  analysis::PeriodicOrbit exact;
  int period = 0;
  for (int k_try : walk_periods(walk, settings.max_period, settings.settle_tolerance, settings.period_rule)) {
    exact = exact_orbit_of(k, walk.sections.back(), k_try);
    if (!exact.found()) continue;
    period = reduced_period(analysis::orbit_points(kneed_section_map(k), exact.newton.fixed_point, k_try), k_try,
                            analysis::AnalysisSettings{}.periodicity_tolerance);
    if (period != k_try) {
      exact = exact_orbit_of(k, exact.newton.fixed_point, period);
      if (!exact.found()) period = 0;
    }
    break;
  }
  if (!exact.found()) {
    s.failure = "the exact model has " + exact.failure;
    return s;
  }
  s.exact_max_multiplier = exact.multipliers.max_modulus;
  const analysis::StrideMap ode_map = walker_stride_map(walker, sim);
  const analysis::PeriodicOrbit on_ode = analysis::periodic_orbit(ode_map, ode.sections.back(), period, walker_analysis_settings());
  if (!on_ode.found()) {
    s.failure = "the ODE walker has " + on_ode.failure;
    return s;
  }
  s.ode_max_multiplier = on_ode.multipliers.max_modulus;
  const Eigen::VectorXd& ode_x = on_ode.newton.fixed_point;
  const auto exact_points = analysis::orbit_points(kneed_section_map(k), exact.newton.fixed_point, period);
  s.end_distance = std::max(analysis::distance_to_nearest(ode.sections.back(), analysis::orbit_points(ode_map, ode_x, period)),
                            analysis::distance_to_nearest(walk.sections.back(), exact_points));
  s.orbit_distance = analysis::distance_to_nearest(ode_x, exact_points);
  const double multiplier_difference = std::fabs(s.ode_max_multiplier - s.exact_max_multiplier);
  if (!(s.end_distance <= settings.settle_tolerance)) {
    s.failure = "the walks do not settle on their period-" + std::to_string(period) + " orbits: one ends " +
                significant_text(s.end_distance, 3) + " from its own (tolerance " + significant_text(settings.settle_tolerance, 3) + ")";
    return s;
  }
  if (!(s.orbit_distance <= settings.orbit_tolerance && multiplier_difference <= settings.multiplier_tolerance)) {
    s.failure = "the two models walk different gaits: period-" + std::to_string(period) + " orbits " +
                significant_text(s.orbit_distance, 3) + " apart (tolerance " + significant_text(settings.orbit_tolerance, 3) +
                "), max |λ| ODE " + significant_text(s.ode_max_multiplier, 3) + ", exact " +
                significant_text(s.exact_max_multiplier, 3) + " (tolerance " + significant_text(settings.multiplier_tolerance, 3) + ")";
    return s;
  }
  s.period = period;
  s.max_multiplier = std::max(s.ode_max_multiplier, s.exact_max_multiplier);
  s.fitness += 1.0 + 2.0 * std::max(0.0, 1.0 - s.max_multiplier);
  // Rung 4: up the slope along the branch, each orbit Newton's guess for the next, while it stays stable.
  if (s.max_multiplier < 1.0) {
    KneedWalker up = k;
    Eigen::VectorXd x = exact.newton.fixed_point;
    for (int i = 1; i <= settings.margin_steps; ++i) {
      up.mechanism.slope = k.mechanism.slope + i * settings.margin_step;
      const analysis::PeriodicOrbit next = exact_orbit_of(up, x, s.period);
      if (!next.found() || !(next.multipliers.max_modulus < 1.0)) break;
      x = next.newton.fixed_point;
      s.stable_margin = i * settings.margin_step;
    }
    if (settings.margin_steps > 0) s.fitness += s.stable_margin / (settings.margin_step * settings.margin_steps);
  }
  return s;
}

}  // namespace pdw::evolve
