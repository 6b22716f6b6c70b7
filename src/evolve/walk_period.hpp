#pragma once
// The period of a walk's gait from its last sections, as the stability score (stability_fitness.hpp)
// and the mass-distribution search (search/mass_pareto.hpp) look for its orbit: the smallest k whose
// last whole cycle repeats, and an orbit of P^k that is really one of a divisor's reduced to it.
// The frontier's objective (search/frontier_objective.hpp) and the stability score before
// stability.max_period (PeriodRule::closest_lag) take the lag whose last section repeats most
// closely instead (docs/frontier.md says why the two rules stay apart).

#include <Eigen/Core>
#include <vector>

#include "analysis/gait_series.hpp"
#include "evolve/period_rule.hpp"

namespace pdw::evolve {

// |x_N − x_{N−k}|_inf: the walk's last section against the one k strides before (+inf when the
// walk is not longer than k).
double last_section_spread(const analysis::GaitSeries& walk, int k);

// The lag 1..max_period with the smallest last_section_spread (the smaller lag on a tie).
int closest_lag(const analysis::GaitSeries& walk, int max_period);

// The periods to try for the walk's orbit, best first, two at most (the second the closest of the
// others).  smallest_repeat: the smallest k <= max_period whose last whole cycle repeats (each of
// the last k sections within `tolerance` of the one k steps before), else the k whose last cycle
// comes closest.  closest_lag: closest_lag(walk, max_period), `tolerance` unused; with max_period 2
// it is the ladder's rule before stability.max_period, 1 and 2 in the order they repeat.
std::vector<int> walk_periods(const analysis::GaitSeries& walk, int max_period, double tolerance,
                              PeriodRule rule = PeriodRule::smallest_repeat);

// The smallest proper divisor d of the orbit's period k whose points repeat after d steps: an orbit
// of P^k that is really one of P^d (a walk converging onto a period-1 orbit with a negative
// multiplier repeats best every second step, and P^2's fixed point is then that orbit).  k if none.
int reduced_period(const std::vector<Eigen::VectorXd>& points, int k, double tolerance);

}  // namespace pdw::evolve
