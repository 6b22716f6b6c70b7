#pragma once
// Floquet multipliers estimated from data with no model: the maximum Floquet multipliers of
// Hurmuzlu & Basdogan (1994) and Dingwell & Kang (2007).  Over the sections of one phase after the
// transient, S(m+1) - S* = J (S(m) - S*) is fitted by ordinary least squares (with an intercept, so
// S* is the fitted fixed point, not assumed to be the mean), in the subspace the deviations span;
// J's eigenvalues are the estimates.  A bootstrap over strides (pairs resampled with replacement,
// a fixed seed) gives each modulus a percentile interval.  Measurement noise biases least squares
// toward 0 (errors in the regressor, Ahn & Hogan 2015): the lag-2 instrumental estimate
// J_iv = C(2) C(1)^-1 (C(k) the lag-k covariance of the deviations) is unbiased under white
// measurement noise; when the two bootstrap intervals (the same resamples) do not overlap the
// estimate carries a warning (the disagreement also shows a map nonlinear at the scale of the
// deviations).

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/floquet.hpp"

namespace pdw::analysis {

struct StationaryFitSettings {
  int bootstrap_samples = 500;
  double confidence = 0.95;             // of the percentile intervals
  std::uint64_t seed = 1;               // of the bootstrap's resampling
  int pairs_per_dimension = 10;         // the fit needs this many stride pairs per coordinate
  // Directions whose singular value is below this x the largest carry no data of their own: the
  // curvature of a constraint surface (the simplest walker's phi' = (1 - cos 2 theta) theta') at
  // 1e-3 of the spread, where a fit would be of rounding and nonlinearity.
  double rank_tolerance = 1e-3;
};

struct StationaryMultipliers {
  MultiplierEstimate estimate;          // values largest first, samples = stride pairs fitted, rank
  Eigen::VectorXd fixed_point;          // S*, in section coordinates (the mean when I - J is singular)
  Eigen::MatrixXd jacobian;             // J in section coordinates (zero off the spanned subspace)
  int period = 1;                       // the fit is of the period-fold map
  int first = 0;                        // the first section used
  int pairs_needed = 0;                 // pairs_per_dimension x coordinates
  double confidence = 0.95;
  int bootstrap_samples = 0;            // resamples whose fit succeeded
  std::vector<double> modulus_low, modulus_high;  // interval of |values[i]| (sorted by modulus)
  double max_modulus_low = 0.0, max_modulus_high = 0.0;
  std::vector<std::complex<double>> instrumental_values;  // the lag-2 estimate (empty if singular)
  double instrumental_max_modulus = 0.0;
  double instrumental_low = NAN, instrumental_high = NAN;  // its bootstrap interval (the same resamples)
  double deviation_scale = 0.0;         // RMS |S(m) - S*| over the pairs (max over coordinates)
  double residual_scale = 0.0;          // RMS of the fit's residuals (max over coordinates)
  std::string bias_warning;             // empty unless the estimate is probably biased
};

// Fits the map of `period` strides to sections[first], sections[first + period], ...  The estimate
// is not ok (failure says why, with the numbers) when there are fewer pairs than pairs_needed.
StationaryMultipliers fit_stationary_multipliers(const std::vector<Eigen::VectorXd>& sections, int first,
                                                 int period, const StationaryFitSettings& settings = {});

}  // namespace pdw::analysis
