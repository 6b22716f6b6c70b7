#include "search/frontier_objective.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "analysis/energetics.hpp"
#include "analysis/periodic_orbit.hpp"
#include "core/number_text.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walk_period.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::search {
namespace {

analysis::AnalysisSettings newton_settings() {
  analysis::AnalysisSettings s;
  s.newton_max_iterations = 12;  // from a settled walk Newton needs 2-4; a walk that has not settled is not reached
  return s;
}

}  // namespace

GaitAtSlope gait_at_slope(const Walker& walker, double slope, const GaitCheckSettings& settings) {
  GaitAtSlope g;
  g.slope = slope;
  Walker w = walker;
  w.slope = slope;
  evolve::KneedWalker k;
  try {
    k = {kneed::mechanism_from_walker(w), {kneed::initial_state(w), false}, {}};
  } catch (const std::exception& e) {
    g.failure = std::string("the exact model cannot start this walker: ") + e.what();
    return g;
  }
  const analysis::GaitSeries walk = evolve::kneed_gait_series(k, settings.walk_steps);
  g.steps = walk.steps();
  if (walk.fell) {
    g.failure = "falls after " + std::to_string(g.steps) + " strides (" + walk.failure + ")";
    return g;
  }
  // The lag of the closest repeat, not walk_periods' smallest repeating k: docs/frontier.md.
  const int lag = evolve::closest_lag(walk, settings.max_period);
  const double spread = evolve::last_section_spread(walk, lag);
  if (!(spread <= 10.0 * settings.settle_tolerance)) {
    g.failure = "not settled: the last sections repeat at best every " + std::to_string(lag) + " strides, " +
                significant_text(spread, 3) + " apart";
    return g;
  }
  const analysis::StrideMap map = evolve::kneed_section_map(k), jacobian = evolve::kneed_section_jacobian(k);
  const analysis::AnalysisSettings newton = newton_settings();
  analysis::PeriodicOrbit orbit = analysis::periodic_orbit(map, walk.sections.back(), lag, newton, &jacobian);
  if (!orbit.newton.converged) {
    g.failure = "no period-" + std::to_string(lag) + " orbit from the walk's end: " + orbit.newton.failure;
    return g;
  }
  auto points = analysis::orbit_points(map, orbit.newton.fixed_point, lag);
  g.period = evolve::reduced_period(points, lag, newton.periodicity_tolerance);
  if (g.period != lag) {
    orbit = analysis::periodic_orbit(map, orbit.newton.fixed_point, g.period, newton, &jacobian);
    if (!orbit.newton.converged) {
      g.failure = orbit.failure;
      return g;
    }
    points = analysis::orbit_points(map, orbit.newton.fixed_point, g.period);
  }
  const analysis::FloquetMultipliers& m = orbit.multipliers;
  if (!m.ok) {
    g.failure = orbit.failure;
    return g;
  }
  g.max_multiplier = m.max_modulus;
  g.end_distance = analysis::distance_to_nearest(walk.sections.back(), points);
  g.cost_of_transport = analysis::specific_cost_of_transport(walk.energy_lost, walk.step_lengths, walk.mass, walk.gravity,
                                                             g.steps - g.period, g.steps);
  if (!m.stable) {
    g.failure = "the period-" + std::to_string(g.period) + " orbit is unstable (max |λ| " + significant_text(g.max_multiplier, 3) + ")";
    return g;
  }
  if (!(g.end_distance <= settings.settle_tolerance)) {
    g.failure = "the walk ends " + significant_text(g.end_distance, 3) + " from its stable period-" + std::to_string(g.period) +
                " orbit (tolerance " + significant_text(settings.settle_tolerance, 3) + ")";
    return g;
  }
  if (settings.start_perturbation > 0.0)
    for (const double sign : {-1.0, 1.0}) {
      Walker nearby = walker;
      nearby.genes.theta += sign * settings.start_perturbation;
      GaitCheckSettings alone = settings;
      alone.start_perturbation = 0.0;
      const GaitAtSlope n = gait_at_slope(nearby, slope, alone);
      if (!n.reached) {
        g.failure = "knife-edge start: from theta " + std::string(sign < 0 ? "-" : "+") + " " +
                    significant_text(settings.start_perturbation, 3) + ": " + n.failure;
        return g;
      }
    }
  g.reached = true;
  return g;
}

void validate(const ObjectiveSettings& s) {
  const auto bad = [](const std::string& field, double value, const std::string& expected) {
    throw std::invalid_argument("frontier objective: " + field + " = " + significant_text(value, 6) + ", expected " + expected);
  };
  if (!(s.slope_min > 0.0 && s.slope_min < 1.5)) bad("slope_min", s.slope_min, "a slope in (0, 1.5) rad");
  if (!(s.slope_max > s.slope_min && s.slope_max < 1.5)) bad("slope_max", s.slope_max, "above slope_min and below 1.5 rad");
  if (!(s.slope_step > 0.0 && s.slope_step <= s.slope_max - s.slope_min)) bad("slope_step", s.slope_step, "> 0 and at most slope_max - slope_min");
  if (s.bisections < 0 || s.bisections > 30) bad("bisections", s.bisections, "0..30");
  if (s.misses < 1 || s.misses > 1000) bad("misses", s.misses, "1..1000");
  if (s.gait.walk_steps < 2 * s.gait.max_period + 1) bad("walk_steps", s.gait.walk_steps, "at least 2 x max_period + 1");
  if (s.gait.max_period < 1 || s.gait.max_period > 16) bad("max_period", s.gait.max_period, "1..16");
  if (!(s.gait.settle_tolerance > 0.0 && s.gait.settle_tolerance < 1.0)) bad("settle_tolerance", s.gait.settle_tolerance, "in (0, 1)");
  if (!(s.gait.start_perturbation >= 0.0 && s.gait.start_perturbation < 0.1))
    bad("start_perturbation", s.gait.start_perturbation, "in [0, 0.1) rad");
}

FrontierValue frontier_value(const Walker& walker, const ObjectiveSettings& settings) {
  FrontierValue v;
  GaitAtSlope longest;
  std::optional<GaitAtSlope> pass;
  double fail_slope = std::numeric_limits<double>::quiet_NaN();
  const auto try_slope = [&](double slope) {
    ++v.slopes_tried;
    GaitAtSlope g = gait_at_slope(walker, slope, settings.gait);
    if (!g.reached && (v.slopes_tried == 1 || g.steps > longest.steps)) longest = g;
    return g;
  };
  // Up the ladder: every rung until `misses` rungs in a row are not reached after one was (the
  // reached slopes need not be an interval: a start from rest is knife-edge, docs/frontier.md).
  const int rungs = static_cast<int>(std::floor((settings.slope_max - settings.slope_min) / settings.slope_step + 1e-9));
  int missed = 0;
  for (int i = 0; i <= rungs; ++i) {
    const double slope = settings.slope_min + i * settings.slope_step;
    GaitAtSlope g = try_slope(slope);
    if (g.reached) {
      pass = g;
      missed = 0;
      fail_slope = std::numeric_limits<double>::quiet_NaN();
    } else if (pass) {
      if (missed == 0) fail_slope = slope;
      if (++missed >= settings.misses) break;
    }
  }
  if (!pass) {
    v.top = longest;
    v.score = -1.0 + 0.99 * static_cast<double>(longest.steps) / settings.gait.walk_steps;
    return v;
  }
  if (std::isfinite(fail_slope))
    for (int i = 0; i < settings.bisections; ++i) {
      const double mid = 0.5 * (pass->slope + fail_slope);
      GaitAtSlope g = try_slope(mid);
      if (g.reached) pass = g;
      else fail_slope = mid;
    }
  v.reached = true;
  v.top = *pass;
  // The tie-break among walkers of the same frontier slope, below the bisection's resolution.
  v.score = pass->slope + tie_break * (1.0 - pass->max_multiplier);
  return v;
}

}  // namespace pdw::search
