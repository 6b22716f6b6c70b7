#pragma once
// Period, transient and noise floor of a sequence of section states.  A gait has period k when
// the tail of the sequence repeats after k steps: |x(n+k) - x(n)|_inf <= tolerance for each of
// the last tail_comparisons(k) comparisons, which span at least two whole cycles.  The smallest
// such k <= max_period wins, so a period-2 gait (judged on x(n+2) - x(n)) is told apart from a
// period-1 one whose noise exceeds the tolerance: the latter has no k at all.  Two cycles, not
// a fixed 8 comparisons, because a noisy gait whose wander straddles the tolerance otherwise
// passes at some long k by chance (a period-2 walker wandering by 4e-4 was called "period 14").

#include <Eigen/Core>
#include <vector>

#include "analysis/settings.hpp"

namespace pdw::analysis {

// |x(n+k) - x(n)|_inf for n = 0 .. size-1-k (empty when the sequence is too short).
std::vector<double> k_step_differences(const std::vector<Eigen::VectorXd>& x, int k);

// The largest of the last `tail` k-step differences; +inf when fewer than `tail` exist.
double tail_spread(const std::vector<Eigen::VectorXd>& x, int k, int tail);

// Comparisons judged at lag k: max(tail_steps, 2k).
int tail_comparisons(int k, const AnalysisSettings& settings);

// Smallest k in 1..max_period whose tail spread over tail_comparisons(k) is within periodicity_tolerance;
// 0 if none.
int detect_period(const std::vector<Eigen::VectorXd>& x, const AnalysisSettings& settings);

// The lag k (1-based index into `tail_spreads`, the tail spreads for k = 1, 2, ...) at which a gait
// with no period comes closest to repeating; ties go to the shortest.  1 when the list is empty.
int nearest_period(const std::vector<double>& tail_spreads);

// Number of leading states before every later state stays within `tolerance` of the limit
// cycle, taken as the last `period` states of the sequence (matched by phase).  Returns -1 when
// period < 1 or the sequence is empty.
int transient_length(const std::vector<Eigen::VectorXd>& x, int period, double tolerance);

// The spread at which the orbit stops converging: the median of the last `tail` k-step
// differences (k = period; analyse_gait passes a gait with no period its nearest k, the lag of its
// smallest tail spread).  For a converged limit cycle it is
// the integration noise; for a bounded, nearly periodic gait it is the size of its wandering.
double noise_floor(const std::vector<Eigen::VectorXd>& x, int period, int tail);

}  // namespace pdw::analysis
