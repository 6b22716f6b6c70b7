#include "evolve/stability_fitness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "evolve/kneed_walk.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::evolve {
namespace {

struct Orbit {
  bool found = false;
  Eigen::VectorXd x;
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();
  std::string failure;
};

Orbit orbit_of(const KneedWalker& walker, const Eigen::VectorXd& guess, int k) {
  const analysis::AnalysisSettings settings;  // the exact model's: clean strides
  const analysis::StrideMap map = kneed_section_map(walker), jacobian = kneed_section_jacobian(walker);
  const analysis::FixedPointResult r = analysis::find_fixed_point(map, guess, k, settings, &jacobian);
  Orbit o;
  if (!r.converged) {
    o.failure = "no period-" + std::to_string(k) + " orbit: " + r.failure;
    return o;
  }
  const analysis::FloquetMultipliers m = analysis::floquet_multipliers(r.jacobian, settings);
  if (!m.ok) {
    o.failure = "multipliers: " + m.failure;
    return o;
  }
  return {true, r.fixed_point, m.max_modulus, ""};
}

}  // namespace

StabilityScore stability_score(const Walker& walker, const StabilitySettings& settings) {
  StabilityScore s;
  KneedWalker k;
  try {
    k = {kneed::mechanism_from_walker(walker), {kneed::initial_state(walker), false}, {}};
  } catch (const std::invalid_argument& e) {
    s.failure = std::string("the exact model cannot start this walker: ") + e.what();
    return s;
  }
  const analysis::GaitSeries walk = kneed_gait_series(k, settings.walk_steps);
  s.steps = walk.steps();
  for (int i = 0; i < walk.steps(); ++i) {
    s.time += walk.step_periods[i];
    if (std::isfinite(walk.step_lengths[i])) s.distance += walk.step_lengths[i];
  }
  s.fitness = static_cast<double>(s.steps) / settings.walk_steps;
  if (walk.fell) s.failure = walk.failure;
  if (walk.sections.empty()) return s;
  // Newton from where the walk got to: period 1, else period 2.
  Orbit orbit;
  for (int period : {1, 2}) {
    orbit = orbit_of(k, walk.sections.back(), period);
    if (orbit.found) {
      s.period = period;
      break;
    }
  }
  if (!orbit.found) {
    if (s.failure.empty()) s.failure = orbit.failure;
    return s;
  }
  s.max_multiplier = orbit.max_multiplier;
  s.fitness += 1.0 + 2.0 * std::max(0.0, 1.0 - s.max_multiplier);
  // Up the slope along the branch, each orbit Newton's guess for the next, while it stays stable.
  if (s.max_multiplier < 1.0) {
    KneedWalker up = k;
    Eigen::VectorXd x = orbit.x;
    for (int i = 1; i <= settings.margin_steps; ++i) {
      up.mechanism.slope = k.mechanism.slope + i * settings.margin_step;
      const Orbit next = orbit_of(up, x, s.period);
      if (!next.found || !(next.max_multiplier < 1.0)) break;
      x = next.x;
      s.stable_margin = i * settings.margin_step;
    }
    s.fitness += s.stable_margin / (settings.margin_step * settings.margin_steps);
  }
  return s;
}

}  // namespace pdw::evolve
