#pragma once
// The period of a walk's gait from its last sections, as the stability score (stability_fitness.hpp)
// and the mass-distribution search (search/mass_pareto.hpp) look for its orbit: the smallest k whose
// last whole cycle repeats, and an orbit of P^k that is really one of a divisor's reduced to it.

#include <Eigen/Core>
#include <vector>

#include "analysis/gait_series.hpp"

namespace pdw::evolve {

// The periods to try for the walk's orbit, best first: the smallest k <= max_period whose last whole
// cycle repeats (each of the last k sections within `tolerance` of the one k steps before), else the
// k whose last cycle comes closest; then the closest of the others.  Two, as the ladder tried 1 and 2.
std::vector<int> walk_periods(const analysis::GaitSeries& walk, int max_period, double tolerance);

// The smallest proper divisor d of the orbit's period k whose points repeat after d steps: an orbit
// of P^k that is really one of P^d (a walk converging onto a period-1 orbit with a negative
// multiplier repeats best every second step, and P^2's fixed point is then that orbit).  k if none.
int reduced_period(const std::vector<Eigen::VectorXd>& points, int k, double tolerance);

}  // namespace pdw::evolve
