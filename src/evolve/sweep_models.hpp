#pragma once
// The models `pdw sweep` sweeps, each as what a sweep needs of it: the family of stride maps in
// the slope, where its period-1 orbit starts, the names of its section coordinates and its
// numerical defaults (docs/sweep.md), which the command's flags may override.  The simplest
// walking model (Garcia et al.), the ODE walker and the exact planar model (kneed).

#include <optional>
#include <string>
#include <vector>

#include "analysis/stride_map_family.hpp"
#include "analysis/sweep.hpp"
#include "evolve/kneed_walk.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

// A model's numerical defaults; SweepOverrides (the flags) replace any of them.
struct SweepDefaults {
  double newton_tolerance, fd_step, slope_difference_step, periodicity_tolerance;
  int transient, kept;
  std::optional<double> constraint_multiplier_tolerance;  // the corrector's, when not its default
  std::optional<double> slope_tolerance;                  // a bifurcation's bracket, when not its default
};
struct SweepOverrides {
  std::optional<double> newton_tolerance, fd_step, periodicity_tolerance;
  std::optional<int> transient, kept;
};

struct SweepModel {
  analysis::StrideMapFamily family;
  analysis::SweepStart start;
  std::vector<std::string> coordinates;
  SweepDefaults defaults;
  std::vector<std::string> warnings;  // what the sweep's reader should know of the model
};

// The model's defaults, or the overrides, in `settings`.
void configure_sweep(const SweepModel& model, const SweepOverrides& overrides, analysis::SweepSettings& settings);

// The simplest model's own slope: Garcia et al.'s long-period gait at 0.009.
inline constexpr double simplest_own_slope = 0.009;

// Each model's orbit solved for at `start_slope`; the brute force starts at `first_slope`.
// Throws analysis::NoOrbitAtStart when there is no orbit to start from.
SweepModel simplest_sweep_model(double start_slope, double first_slope);
// A walker's free walk of `walk_steps` steps starts Newton (evolve/walker_sweep.hpp).
SweepModel ode_sweep_model(const Walker& walker, const SimSettings& sim, double start_slope, double first_slope,
                           int walk_steps);
SweepModel kneed_sweep_model(const KneedWalker& walker, double start_slope, double first_slope, int walk_steps);

}  // namespace pdw::evolve
