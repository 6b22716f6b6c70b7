#include "evolve/sweep_models.hpp"

#include <stdexcept>

#include "analysis/simplest_walker.hpp"
#include "evolve/walker_stride_map.hpp"
#include "evolve/walker_sweep.hpp"
#include "kneed/stride_map.hpp"

namespace pdw::evolve {

void configure_sweep(const SweepModel& model, const SweepOverrides& o, analysis::SweepSettings& settings) {
  const SweepDefaults& d = model.defaults;
  auto& a = settings.continuation.corrector.analysis;
  a.newton_tolerance = o.newton_tolerance.value_or(d.newton_tolerance);
  a.finite_difference_step = o.fd_step.value_or(d.fd_step);
  settings.continuation.corrector.slope_difference_step = d.slope_difference_step;
  settings.brute.analysis.periodicity_tolerance = o.periodicity_tolerance.value_or(d.periodicity_tolerance);
  settings.brute.transient_steps = o.transient.value_or(d.transient);
  settings.brute.kept_steps = o.kept.value_or(d.kept);
  if (d.constraint_multiplier_tolerance) a.constraint_multiplier_tolerance = *d.constraint_multiplier_tolerance;
  if (d.slope_tolerance) settings.slope_tolerance = *d.slope_tolerance;
}

SweepModel simplest_sweep_model(double start_slope, double first_slope) {
  SweepModel m;
  m.family = analysis::simplest_walker_family(analysis::SimplestWalker{});
  m.start.slope = start_slope;
  try {
    m.start.orbit_guess = analysis::simplest_walker_period_one_gait(start_slope, analysis::SimplestGait::long_period);
    m.start.walk_start = analysis::simplest_walker_period_one_gait(first_slope, analysis::SimplestGait::long_period);
  } catch (const std::runtime_error& e) {
    throw analysis::NoOrbitAtStart(e.what());
  }
  m.coordinates = analysis::simplest_walker_coordinates();
  m.defaults = {.newton_tolerance = 1e-11, .fd_step = 1e-6, .slope_difference_step = 1e-6, .periodicity_tolerance = 1e-8,
                .transient = 250, .kept = 48, .constraint_multiplier_tolerance = std::nullopt, .slope_tolerance = std::nullopt};
  return m;
}

SweepModel ode_sweep_model(const Walker& walker, const SimSettings& sim, double start_slope, double first_slope,
                           int walk_steps) {
  SweepModel m;
  m.family = walker_stride_map_family(walker, sim);
  m.start = walker_sweep_start(walker, sim, start_slope, first_slope, walk_steps);
  m.coordinates = walker_section_coordinates();
  m.warnings.push_back(
      "the ODE walker's stride map is not smooth at the scale finite differences probe (docs/analysis.md): its "
      "multipliers, and so the stability and the bifurcation slopes here, change with the time step dt and the finite-difference step fd_step; treat "
      "them as rough until they agree across settings");
  m.defaults = {.newton_tolerance = 1e-4, .fd_step = 1e-3, .slope_difference_step = 1e-3, .periodicity_tolerance = 1e-4,
                .transient = 60, .kept = 24, .constraint_multiplier_tolerance = 1e-3, .slope_tolerance = 1e-7};
  return m;
}

SweepModel kneed_sweep_model(const KneedWalker& walker, double start_slope, double first_slope, int walk_steps) {
  SweepModel m;
  m.family = kneed_stride_map_family(walker);
  m.start = kneed_sweep_start(walker, start_slope, first_slope, walk_steps);
  m.coordinates = kneed::section_coordinates();
  // fd_step is unused: the family's Jacobians are exact.
  m.defaults = {.newton_tolerance = 1e-10, .fd_step = 1e-6, .slope_difference_step = 1e-6, .periodicity_tolerance = 1e-8,
                .transient = 200, .kept = 48, .constraint_multiplier_tolerance = std::nullopt, .slope_tolerance = std::nullopt};
  return m;
}

}  // namespace pdw::evolve
