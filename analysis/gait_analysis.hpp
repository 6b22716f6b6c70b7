#pragma once
// The analyser's one entry point: a walk (and, when the model can restart a step from a section
// state, its stride map) in, everything the issue asks for out.  The CLI, the report writers and
// users' tests all go through analyse_gait, for any walking model.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/gait_series.hpp"
#include "analysis/jacobian_check.hpp"
#include "analysis/return_map.hpp"
#include "analysis/roughness.hpp"
#include "analysis/settings.hpp"
#include "analysis/stride_map.hpp"

namespace pdw::analysis {

enum class GaitOutcome { fell, not_periodic, periodic };
const char* to_string(GaitOutcome outcome);  // "fell", "not_periodic", "periodic"

struct GaitAnalysis {
  AnalysisSettings settings;
  GaitSeries series;
  GaitOutcome outcome = GaitOutcome::not_periodic;
  int period = 0;                    // 0 = no period <= max_period
  int transient_steps = -1;          // -1 when not periodic
  double noise_floor = 0.0;          // see periodicity.hpp
  std::vector<double> tail_spreads;  // tail spread for k = 1 .. max_period over tail_comparisons(k) (+inf: too short)
  std::vector<ReturnMapRow> return_map;
  // Newton on P^orbit_period, its Jacobian from finite differences or exact (present when a map
  // was given and the gait is periodic or nearly periodic, see
  // AnalysisSettings::near_periodic_factor; converged or not, with its failure).
  int orbit_period = 0;              // k of the orbit searched: the period, the nearest one, or 0
  bool near_periodic = false;        // not periodic, but Newton was run at its nearest period
  std::optional<FixedPointResult> fixed_point;
  std::optional<FloquetMultipliers> multipliers;
  // The finite-difference multipliers checked at a smaller step (present when Newton converged
  // with a finite-difference Jacobian and settings.check_jacobian).  When not reliable, no
  // stability is claimed.
  std::optional<JacobianCheck> jacobian_check;
  bool multipliers_reliable() const { return !jacobian_check || jacobian_check->reliable; }
  MultiplierEstimate estimated_multipliers;  // least squares on the transient (cross-check)
  double cost_of_transport = 0.0;    // over the steps after the transient (all, if not periodic); NaN if unknown
  double mean_energy_lost_per_step = 0.0;  // same steps; NaN if unknown
  double speed = 0.0;                // summed step lengths / summed step periods, same steps; NaN if unknown
  // Stability: from the Floquet multipliers when known, else from the estimate.
  bool stability_known = false;
  bool stable = false;
  double max_floquet_modulus = 0.0;
  // A walk that converged onto its orbit while a multiplier lies outside the unit circle
  // contradicts itself: then this says so with both numbers, and no stability is claimed.
  std::string inconsistency;
  // The stride map's difference quotients (when settings.probe_roughness and a map was given), at
  // the fixed point when Newton converged, else at the last section.
  std::optional<RoughnessProbe> roughness;
};

// Throws std::invalid_argument for an inconsistent series or bad settings.  `map` may be null
// (no fixed point, no Floquet multipliers; stability then comes from the least-squares fit).
// `differentiated` (may be null) is the same map returning its exact Jacobian
// (StrideOutcome::jacobian); Newton then uses it instead of finite differences.
GaitAnalysis analyse_gait(const GaitSeries& series, const StrideMap* map, const AnalysisSettings& settings,
                        const StrideMap* differentiated = nullptr);

}  // namespace pdw::analysis
