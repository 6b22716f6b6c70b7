#pragma once
// The mean first-passage time (MFPT) of a walker on a slope that varies randomly from step to step,
// by Monte Carlo: `walks` walks from the gait's section state, each step on a slope drawn from
// N(mean, sigma^2), each until it falls or `max_steps` steps.  With F falls in S steps walked in
// all (walks cut short at max_steps included: they are censored), a fall is a Poisson event of
// rate 1 / MFPT per step, so MFPT = S / F and its confidence interval is the exact Poisson one,
// [2S / chi2_{2F+2}(1 - a/2), 2S / chi2_{2F}(a/2)] (a = 1 - confidence); with no fall, only the lower
// bound 2S / chi2_2(confidence).  Deterministic by seed (random_slope.hpp).  Plain functions on a
// StrideMapFamily: no walker, no model.

#include <Eigen/Core>
#include <cstdint>

#include "analysis/random_slope.hpp"
#include "analysis/stride_map_family.hpp"

namespace pdw::analysis {

struct MonteCarloSettings {
  int walks = 100;
  int max_steps = 1000;       // per walk
  std::uint64_t seed = 1;
  double confidence = 0.95;
};

struct FirstPassageMonteCarlo {
  int walks = 0, falls = 0;
  long long steps = 0;        // walked in all
  double mfpt = 0.0;          // steps / falls; +inf with no fall
  double lower = 0.0, upper = 0.0;  // the interval; upper = +inf with no fall
  double confidence = 0.0;
  // The range of the section states walked through, per coordinate (for a Markov chain's mesh).
  Eigen::VectorXd low, high;
};

// Throws std::invalid_argument for bad settings or a bad slope.
FirstPassageMonteCarlo first_passage_monte_carlo(const StrideMapFamily& family, const Eigen::VectorXd& start,
                                                 const RandomSlope& slope, const MonteCarloSettings& settings);

}  // namespace pdw::analysis
