#include "analysis/periodicity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pdw::analysis {
namespace {

std::vector<Eigen::VectorXd> series(int n, auto f) {
  std::vector<Eigen::VectorXd> x;
  for (int i = 0; i < n; ++i) x.push_back(f(i));
  return x;
}

Eigen::VectorXd v2(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }

TEST(Periodicity, ConstantSeriesIsPeriodOneWithNoTransient) {
  const auto x = series(20, [](int) { return v2(0.3, -0.2); });
  EXPECT_EQ(detect_period(x, {}), 1);
  EXPECT_EQ(transient_length(x, 1, 1e-6), 0);
  EXPECT_EQ(noise_floor(x, 1, 8), 0.0);
}

TEST(Periodicity, GeometricConvergenceHasTheTransientOfItsDecay) {
  // 0.5^n first drops to <= 1e-6 (relative to the last state, 0.5^59) at n = 20.
  const auto x = series(60, [](int n) { return v2(std::pow(0.5, n), 0.0); });
  EXPECT_EQ(detect_period(x, {}), 1);
  EXPECT_EQ(transient_length(x, 1, 1e-6), 20);
}

TEST(Periodicity, AlternatingSeriesIsPeriodTwoNotOne) {
  const auto x = series(40, [](int n) { return v2(n % 2 ? 0.1 : -0.1, 1.0 + 1e-3 * std::pow(0.6, n)); });
  EXPECT_EQ(detect_period(x, {}), 2);
  EXPECT_GT(tail_spread(x, 1, 8), 0.19);
  EXPECT_LE(tail_spread(x, 2, 8), 1e-6);
}

TEST(Periodicity, PeriodThreeIsFoundAndItsPhasesMatchedInTheTransient) {
  const double cycle[3] = {0.0, 0.5, -0.4};
  const auto x = series(50, [&](int n) { return v2(cycle[n % 3] + (n < 7 ? 0.01 : 0.0), 0.0); });
  EXPECT_EQ(detect_period(x, {}), 3);
  EXPECT_EQ(transient_length(x, 3, 1e-6), 7);
}

TEST(Periodicity, NoisyPeriodOneIsNotPeriodicBelowItsNoiseAndPeriodOneAbove) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> noise(-1e-4, 1e-4);
  const auto x = series(60, [&](int) { return v2(0.2 + noise(rng), -0.2 + noise(rng)); });
  AnalysisSettings tight;
  EXPECT_EQ(detect_period(x, tight), 0) << "noise of 1e-4 must not pass a 1e-6 tolerance at any k";
  AnalysisSettings loose;
  loose.periodicity_tolerance = 1e-3;
  EXPECT_EQ(detect_period(x, loose), 1);
  const double floor = noise_floor(x, 1, 8);
  EXPECT_GT(floor, 1e-5);
  EXPECT_LT(floor, 2e-4);
}

TEST(Periodicity, NoisyPeriodTwoIsPeriodTwoWhenTheNoiseIsUnderTheTolerance) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-1e-8, 1e-8);
  const auto x = series(60, [&](int n) { return v2((n % 2 ? 0.05 : -0.05) + noise(rng), noise(rng)); });
  EXPECT_EQ(detect_period(x, {}), 2);
  EXPECT_LT(noise_floor(x, 2, 8), 2e-8);
}

TEST(Periodicity, ALongPeriodMustRepeatForTwoWholeCycles) {
  // Wandering states whose last 8 lag-8 comparisons happen to be exact, the 8 before not: a
  // near-return by chance, not a period-8 orbit.  The 16 last states are the 8 before them
  // repeated; everything earlier is distinct.
  const auto wander = [](int n) { return v2(0.1 * std::sin(1.7 * n), 0.1 * std::cos(2.3 * n)); };
  const int n = 40;
  const auto by_chance = series(n, [&](int i) { return i >= n - 8 ? wander(i - 8) : wander(i); });
  EXPECT_LE(tail_spread(by_chance, 8, 8), 1e-12);
  EXPECT_GT(tail_spread(by_chance, 8, 16), 1e-3);
  EXPECT_EQ(tail_comparisons(8, {}), 16);
  EXPECT_EQ(detect_period(by_chance, {}), 0);
  // A true period-8 orbit over the same length is found.
  const auto periodic = series(n, [&](int i) { return wander(i % 8); });
  EXPECT_EQ(detect_period(periodic, {}), 8);
  // Short periods keep the fixed tail of 8.
  EXPECT_EQ(tail_comparisons(2, {}), 8);
}

TEST(Periodicity, TooShortASeriesHasNoPeriod) {
  const auto x = series(5, [](int) { return v2(0.0, 0.0); });
  EXPECT_TRUE(std::isinf(tail_spread(x, 1, 8)));
  EXPECT_EQ(detect_period(x, {}), 0);
  EXPECT_EQ(transient_length(x, 0, 1e-6), -1);
}

}  // namespace
}  // namespace pdw::analysis
