// The sweep's answer must not depend on the slope grid: the simplest walker's first two flips
// (period 1 -> 2 and 2 -> 4) come out at the same slopes, to 1e-6, whatever the grid step and
// wherever the range starts, and the branches never contradict the sweep's own brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/simplest_walker.hpp"
#include "analysis/sweep.hpp"

namespace pdw::analysis {
namespace {

// docs/sweep.md, from the 2e-5 grid (brackets below 1e-10).
constexpr double first_flip = 0.0150884380;
constexpr double second_flip = 0.0176693748;

// The grid A, A + step, ..., up to 0.0185, swept as `pdw sweep --model simplest` does (its
// settings: the continuation steps no longer in slope than the grid).
SweepResult sweep_grid(double from, double step, bool brute_force, int max_period) {
  std::vector<double> slopes;
  for (int i = 0; from + i * step <= 0.0185 + 1e-12; ++i) slopes.push_back(from + i * step);
  SweepSettings s;
  s.continuation.max_slope_step = step;
  s.continuation.corrector.analysis.newton_tolerance = 1e-11;
  s.continuation.corrector.analysis.finite_difference_step = 1e-6;
  s.continuation.corrector.slope_difference_step = 1e-6;
  s.max_period = max_period;
  s.brute_force = brute_force;
  s.brute.analysis.periodicity_tolerance = 1e-8;
  SweepStart start;
  start.slope = from;
  start.orbit_guess = simplest_walker_period_one_gait(from, SimplestGait::long_period);
  start.walk_start = start.orbit_guess;
  return sweep_slopes(simplest_walker_family(), slopes, start, s);
}

std::vector<double> flip_slopes(const SweepResult& r, int period_before) {
  std::vector<double> out;
  for (const Bifurcation& b : r.bifurcations)
    if (b.kind == BifurcationKind::flip && b.period_before == period_before) out.push_back(b.slope);
  return out;
}

std::string report(const SweepResult& r) {
  std::string text;
  for (const Branch& b : r.branches)
    text += "branch period " + std::to_string(b.period) + " " + std::to_string(b.points.size()) + " points, " +
            b.origin + "; ends: " + (b.ends.empty() ? "" : b.ends.back()) + "\n";
  for (const auto& n : r.notes) text += "note: " + n + "\n";
  return text;
}

// Grid steps from 2.5e-4 to 1e-3 (a spread of 8: every step of 5e-5, 48 sweeps, passes too but
// takes 5 s of CPU) from 3 range starts, the continuation only (the brute force is the next
// test's): 24 sweeps, about 2.5 s.
TEST(SweepGrid, TheFirstTwoFlipsDoNotDependOnTheGridStepOrTheRangeStart) {
  for (double from : {0.012, 0.01237, 0.0131}) {
    for (double step : {2.5e-4, 3e-4, 3.5e-4, 4.5e-4, 5e-4, 6.5e-4, 8e-4, 1e-3}) {
      const SweepResult r = sweep_grid(from, step, false, 2);
      const std::string where = "range " + std::to_string(from) + ":0.0185:" + std::to_string(step) + "\n" + report(r);
      const auto one = flip_slopes(r, 1), two = flip_slopes(r, 2);
      ASSERT_EQ(one.size(), 1u) << where;
      EXPECT_NEAR(one[0], first_flip, 1e-6) << where;
      ASSERT_EQ(two.size(), 1u) << where;
      EXPECT_NEAR(two[0], second_flip, 1e-6) << where;
      // The period-2 branch lies where the period-1 multiplier is past -1: above the first flip.
      for (const Branch& b : r.branches) {
        if (b.period != 2) continue;
        for (const OrbitPoint& p : b.points) EXPECT_GE(p.slope, first_flip - 1e-9) << where;
      }
    }
  }
}

// The grid of the issue (0.012:0.0185:0.0005): the brute force walks period 2 from 0.0155 to
// 0.0175 and period 4 at 0.018; the branches must say the same, and the sweep finds no
// disagreement left.
TEST(SweepGrid, TheBranchesAgreeWithTheBruteForceOnACoarseGrid) {
  const SweepResult r = sweep_grid(0.012, 0.0005, true, 8);
  ASSERT_TRUE(r.brute_force);
  for (const Disagreement& d : r.disagreements) EXPECT_TRUE(d.resolved()) << d.detail << "\n" << report(r);
  int checked = 0;
  for (const AttractorSample& a : r.brute_force->samples) {
    if (a.period < 1) continue;
    const bool covered = std::any_of(r.branches.begin(), r.branches.end(), [&](const Branch& b) {
      return b.period == a.period && stable_at(b, a.slope);
    });
    EXPECT_TRUE(covered) << "period " << a.period << " at " << a.slope << "\n" << report(r);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace pdw::analysis
