#include "evolve/walker_analysis.hpp"

#include "evolve/walker_stride_map.hpp"

namespace pdw::evolve {

analysis::AnalysisSettings walker_analysis_settings() {
  analysis::AnalysisSettings s;
  s.periodicity_tolerance = s.transient_tolerance = 1e-6;
  s.finite_difference_step = 1e-5;
  s.newton_tolerance = 1e-9;
  return s;
}

analysis::GaitAnalysis analyse_walker(const Walker& walker, const SimSettings& sim, int steps,
                                    const analysis::AnalysisSettings& settings) {
  const analysis::StrideMap map = walker_stride_map(walker, sim);
  return analysis::analyse_gait(walker_gait_series(walker, sim, steps), &map, settings);
}

analysis::AnalysisSettings with_overrides(analysis::AnalysisSettings s, const AnalysisOverrides& o) {
  if (o.tolerance) s.periodicity_tolerance = s.transient_tolerance = *o.tolerance;
  if (o.fd_step) s.finite_difference_step = *o.fd_step;
  if (o.newton_tolerance) s.newton_tolerance = *o.newton_tolerance;
  return s;
}

}  // namespace pdw::evolve
