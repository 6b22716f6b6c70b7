#pragma once
// The analyser on measured sections (another simulator's, a robot's, a gait lab's), where there is
// no stride map and the sections are noisy.  The noise floor is estimated from the data, not
// assumed: the RMS scatter of the last quarter of the sections about their k phase means (at the
// k that scatters least, the shortest within 1.5x of it, so that a period-1 gait is not called
// period 2 because its noise alternates); the periodicity and transient tolerances are
// noise_factor x that floor (unless given), and analyse_gait does the rest with no map (period,
// transient, return maps).  The multipliers are then estimated from the strides after the
// transient (stationary_multipliers.hpp), and the gait is stable when the whole bootstrap interval
// of the largest modulus is inside the unit circle, unstable when it is all outside, and of
// unknown stability when it straddles 1 (the verdict says which).  Noise-free sections that
// converge leave too few strides after the transient: their multipliers come from the decay of the
// transient instead (analyse_gait's least squares, no interval), and say so.
// What data cannot tell: a chaotic wander smaller than noise_factor x its own scatter reads as a
// noisy period-k gait; the noise floor is reported so it can be judged against the gait's size.

#include <optional>
#include <string>

#include "analysis/gait_analysis.hpp"
#include "analysis/stationary_multipliers.hpp"
#include "analysis/verdict.hpp"

namespace pdw::analysis {

struct DataAnalysisSettings {
  AnalysisSettings gait;                    // max_period, tail_steps; its tolerances are replaced unless `tolerance`
  std::optional<double> tolerance;          // periodicity and transient tolerance; unset: from the data
  double noise_factor = 8.0;                // tolerance = noise_factor x the estimated noise floor
  StationaryFitSettings fit;
};

struct DataAnalysis {
  GaitAnalysis gait;                        // its estimated_multipliers and stability are the fit's
  double noise_floor = 0.0;                 // estimated from the data (see above) [section units]
  int noise_floor_period = 1;               // the k it was estimated at
  bool tolerance_from_data = true;
  StationaryMultipliers multipliers;        // fitted when the gait is periodic
  // Noise-free sections (another simulator's) converge, and too few strides are left after the
  // transient for the fit: then the multipliers are analyse_gait's fit of the transient's decay
  // (gait.estimated_multipliers), with no bootstrap interval.
  bool multipliers_from_transient = false;
  MultiplierEstimate transient_multipliers;  // analyse_gait's fit of the transient (ok or why not)
  // The period at half and twice the tolerance (0: none): a period the data settle reads the same
  // at twice the tolerance and the same or none (below the noise) at half; when not, the verdict
  // says so and calls the gait not periodic and stable.
  int period_at_half_tolerance = 0, period_at_double_tolerance = 0;
  PeriodicityVerdict verdict;               // judge(gait) plus the estimate's interval and warnings
};

// Sections measured rather than simulated (io::series_from_csv returns them): a GaitSeries that
// the GoogleTest assertions (gtest_periodicity.hpp) analyse with analyse_sections, the noise floor
// from the data, instead of analyse_gait's tolerances for simulated walks.
struct MeasuredSections : GaitSeries {
  MeasuredSections() = default;
  explicit MeasuredSections(GaitSeries series) : GaitSeries(std::move(series)) {}
};

// Sections the analysis needs at the least: the fit's pairs_per_dimension x coordinates pairs of
// one phase (period 1, no transient) and one more.
int sections_needed(const GaitSeries& series, const DataAnalysisSettings& settings = {});

// The RMS scatter (largest coordinate's) of the last quarter of `x` (at least 4 k states) about
// its k phase means, for k = 1 .. max_period; +inf where too short.
std::vector<double> phase_scatter(const std::vector<Eigen::VectorXd>& x, int max_period);

// Throws std::invalid_argument for bad settings or an inconsistent series.
DataAnalysis analyse_sections(const GaitSeries& series, const DataAnalysisSettings& settings = {});

}  // namespace pdw::analysis
