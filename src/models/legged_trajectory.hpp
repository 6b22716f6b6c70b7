#pragma once
// The legged walkers' simulation result (sim/simulate.hpp's SimResult, which the ODE walker and the
// exact model both fill) as a models::Trajectory: the columns of trajectory.csv as pdw simulate
// always wrote them (with SimSettings::section_samples, a row at each section and the section's
// columns after them), the events, the scene snapshots as frames, and summary.json's walk fields.

#include "models/model.hpp"
#include "sim/simulate.hpp"

namespace pdw::models {

// `walker`, `model` and `settings` are what summary.json echoes of them.
Trajectory legged_trajectory(SimResult result, nlohmann::json walker, nlohmann::json model, const SimSettings& settings);

// The legged walkers' settings for a simulation within `limits`.
SimSettings with_limits(SimSettings sim, const SimulationLimits& limits);

}  // namespace pdw::models
