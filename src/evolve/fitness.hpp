#pragma once
// Equation 2 of the paper on the hip: F = α·ΔY − β·|ΔZ|max − γ·⟨ΔZ⟩ − μ·|ΔX|, plus an optional
// term beyond the paper, −ρ·(step-period irregularity), that favours periodic gaits over walks that
// wander (ρ = 0 by default: the paper's fitness, bit for bit).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/simulate.hpp"

namespace pdw::evolve {

struct FitnessWeights {
  double alpha = 1.0;  // distance down the slope
  double beta = 1.0;   // largest hip height change (jumpers, explosions)
  double gamma = 1.0;  // mean hip height change (the paper's most important term)
  double mu = 1.0;     // sideways drift out of the x = 0 plane
  double rho = 0.0;    // step-period irregularity (beyond the paper)
};

// How far the walk is from a period-1 or period-2 gait: Σ |T(n) − T(n−k)| over the second half of
// the step periods T, for the better of k = 1 and 2 (time units; 0 for a periodic gait).  Summed, not
// averaged, so that it grows with the walk like ΔY does.  0 with fewer than 6 heel strikes.
inline double step_irregularity(const SimResult& r) {
  std::vector<double> strikes;
  for (const auto& e : r.events)
    if (e.kind == GaitEventKind::heel_strike) strikes.push_back(e.time);
  if (strikes.size() < 6) return 0.0;
  std::vector<double> periods;
  for (std::size_t i = 1; i < strikes.size(); ++i) periods.push_back(strikes[i] - strikes[i - 1]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k : {1u, 2u}) {
    double sum = 0.0;
    for (std::size_t n = std::max(periods.size() / 2, k); n < periods.size(); ++n) sum += std::fabs(periods[n] - periods[n - k]);
    best = std::min(best, sum);
  }
  return best;
}

inline double fitness(const SimResult& r, const FitnessWeights& w) {
  const double f = w.alpha * r.distance - w.beta * r.hip_dz_max - w.gamma * r.hip_dz_mean - w.mu * r.lateral;
  return w.rho == 0.0 ? f : f - w.rho * step_irregularity(r);
}

}  // namespace pdw::evolve
