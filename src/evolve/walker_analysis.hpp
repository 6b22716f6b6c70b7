#pragma once
// The ODE walker through the gait analyser: its walk and stride map (walker_stride_map.hpp) into
// analysis::analyse_gait, with the settings its integration noise calls for.

#include <optional>

#include "analysis/gait_analysis.hpp"
#include "analysis/settings.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::evolve {

// The ODE walker's free walk settles to ~1e-11 (docs/analysis.md), so it shares the reference
// model's periodicity tolerance (1e-6); its stride map is smooth from 1e-7 to ~3e-4 (kinks where
// the order of its collisions changes further out), so its difference step is 1e-5, and Newton
// stops at 1e-9, two decades above the map's noise.
analysis::AnalysisSettings walker_analysis_settings();

// What a user may set of an analysis's numerical settings (pdw analyse's flags); each one given
// replaces the model's default.
struct AnalysisOverrides {
  std::optional<double> tolerance;  // periodicity and transient
  std::optional<double> fd_step, newton_tolerance;
};
analysis::AnalysisSettings with_overrides(analysis::AnalysisSettings defaults, const AnalysisOverrides& overrides);

// Simulates `steps` heel strikes with `sim` and analyses them: period, transient, fixed point,
// Floquet multipliers.
analysis::GaitAnalysis analyse_walker(const Walker& walker, const SimSettings& sim, int steps,
                                    const analysis::AnalysisSettings& settings = walker_analysis_settings());

}  // namespace pdw::evolve
