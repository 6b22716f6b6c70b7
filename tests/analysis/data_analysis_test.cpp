// The analyser on data with no model: a known 3-D linear map walked with process noise (the
// estimated multipliers within 0.05 of its eigenvalues, period 1, stable), a noisy period-2 map,
// the noise floor against its closed form, the bias warning under measurement noise, and too few
// sections.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <random>

#include "analysis/data_analysis.hpp"
#include "analysis/data_table.hpp"

namespace pdw::analysis {
namespace {

// J = P diag-block(0.5 +- 0.3i, -0.2) P^-1: eigenvalues 0.5 +- 0.3i (|.| 0.583) and -0.2.
Eigen::Matrix3d linear_map() {
  Eigen::Matrix3d block;
  block << 0.5, 0.3, 0, -0.3, 0.5, 0, 0, 0, -0.2;
  Eigen::Matrix3d p;
  p << 1, 0.4, 0.1, 0.2, 1, -0.3, 0.1, 0.5, 1;
  return p * block * p.inverse();
}

const std::vector<std::complex<double>> eigenvalues_of_map{{0.5, 0.3}, {0.5, -0.3}, {-0.2, 0}};

// x(n+1) = c + J (x(n) - c) + process noise; measured with measurement noise.
GaitSeries walk(int sections, double process, double measurement, std::uint64_t seed) {
  const Eigen::Matrix3d j = linear_map();
  const Eigen::Vector3d c(0.2, -0.2, 0.4);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> w(0.0, process), v(0.0, measurement > 0 ? measurement : 1.0);
  DataTable t;
  t.columns = {"time", "theta", "theta_rate", "phi"};
  Eigen::Vector3d x = c + Eigen::Vector3d(0.01, 0.0, 0.0);
  for (int n = 0; n < sections; ++n) {
    t.values.push_back(1.5 * n);
    for (int i = 0; i < 3; ++i) t.values.push_back(x(i) + (measurement > 0 ? v(rng) : 0.0));
    x = c + j * (x - c) + Eigen::Vector3d(w(rng), w(rng), w(rng));
  }
  return series_from_table(t);
}

TEST(DataAnalysis, LinearMapWithProcessNoiseGivesItsEigenvaluesPeriodOneStable) {
  const auto d = analyse_sections(walk(1000, 1e-3, 0, 1));
  EXPECT_EQ(d.gait.period, 1);
  EXPECT_TRUE(d.verdict.periodic_and_stable()) << d.verdict.explanation();
  ASSERT_TRUE(d.multipliers.estimate.ok) << d.multipliers.estimate.failure;
  ASSERT_EQ(d.multipliers.estimate.values.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(d.multipliers.estimate.values[i] - eigenvalues_of_map[i]), 0.05)
        << i << ": " << d.multipliers.estimate.values[i];
  EXPECT_LT(d.multipliers.max_modulus_high - d.multipliers.max_modulus_low, 0.2);
  // The fitted fixed point is the map's centre, to the noise over sqrt(strides).
  EXPECT_LT((d.multipliers.fixed_point - Eigen::Vector3d(0.2, -0.2, 0.4)).lpNorm<Eigen::Infinity>(), 3e-4);
  EXPECT_TRUE(d.multipliers.bias_warning.empty()) << d.multipliers.bias_warning;
  EXPECT_TRUE(d.tolerance_from_data);
  EXPECT_TRUE(d.period_at_half_tolerance == 1 || d.period_at_half_tolerance == 0);
  EXPECT_EQ(d.period_at_double_tolerance, 1);
}

TEST(DataAnalysis, APeriodThatDependsOnTheToleranceIsNotAVerdict) {
  // A period-2 alternation of 0.05 under noise 0.005: the tolerance (8x the scatter) hovers at the
  // alternation, so halving or doubling it changes the period.
  std::mt19937_64 rng(12);
  std::normal_distribution<double> w(0.0, 1.0);
  DataTable t;
  t.columns = {"x"};
  for (int n = 0; n < 400; ++n) t.values.push_back((n % 2 ? 0.025 : -0.025) + 0.005 * w(rng));
  DataAnalysisSettings s;
  s.noise_factor = 2.0;
  const auto d = analyse_sections(series_from_table(t), s);
  const bool settled = (d.period_at_half_tolerance == 0 || d.period_at_half_tolerance == d.gait.period) &&
                       d.period_at_double_tolerance == d.gait.period;
  EXPECT_FALSE(settled) << d.verdict.explanation();
  EXPECT_FALSE(d.verdict.periodic_and_stable());
  EXPECT_NE(d.verdict.explanation().find("the period depends on the tolerance"), std::string::npos);
}

TEST(DataAnalysis, BootstrapIntervalCoversTheMapsModulusAsOftenAsItSays) {
  // 95 % intervals over 60 independent walks: 57 expected to hold |lambda|max; fewer than 51
  // (binomial p < 0.005) would say the interval is too narrow, 60 of 60 is allowed.
  int covered = 0;
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    const auto d = analyse_sections(walk(500, 1e-3, 0, seed));
    const double truth = std::abs(eigenvalues_of_map[0]);
    covered += d.multipliers.max_modulus_low <= truth && truth <= d.multipliers.max_modulus_high;
  }
  EXPECT_GE(covered, 51);
}

TEST(DataAnalysis, NoiseFloorIsTheStationaryScatter) {
  // Stationary covariance S = J S J^T + sigma^2 I; the floor is the largest coordinate's RMS.
  const Eigen::Matrix3d j = linear_map();
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 500; ++i) s = j * s * j.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
  const double expected = std::sqrt(s.diagonal().maxCoeff());
  const auto d = analyse_sections(walk(4000, 1e-3, 0, 2));
  EXPECT_NEAR(d.noise_floor / expected, 1.0, 0.1) << d.noise_floor << " vs " << expected;
  EXPECT_EQ(d.noise_floor_period, 1);
}

TEST(DataAnalysis, SameDataAndSeedGiveTheSameBits) {
  const auto a = analyse_sections(walk(300, 1e-3, 0, 4)), b = analyse_sections(walk(300, 1e-3, 0, 4));
  EXPECT_EQ(a.multipliers.max_modulus_low, b.multipliers.max_modulus_low);
  EXPECT_EQ(a.multipliers.max_modulus_high, b.multipliers.max_modulus_high);
  EXPECT_EQ(a.multipliers.estimate.values, b.multipliers.estimate.values);
}

TEST(DataAnalysis, MeasurementNoiseAboveTheDeviationsIsWarnedOf) {
  // Measurement noise 5x the process noise: least squares is pulled toward 0.
  const auto noisy = analyse_sections(walk(1000, 1e-3, 5e-3, 3));
  ASSERT_TRUE(noisy.multipliers.estimate.ok) << noisy.multipliers.estimate.failure;
  EXPECT_LT(noisy.multipliers.estimate.max_modulus, 0.4);
  EXPECT_FALSE(noisy.multipliers.bias_warning.empty());
  EXPECT_NE(noisy.verdict.explanation().find("warning: "), std::string::npos);
}

TEST(DataAnalysis, NoisyPeriodTwoMapIsPeriodTwoWithItsCycleMultiplier) {
  // The logistic map at r = 3.2 has a stable 2-cycle p, q with multiplier r^2 (1 - 2p)(1 - 2q).
  const double r = 3.2;
  const double p = (r + 1 - std::sqrt((r - 3) * (r + 1))) / (2 * r), q = (r + 1 + std::sqrt((r - 3) * (r + 1))) / (2 * r);
  const double multiplier = r * r * (1 - 2 * p) * (1 - 2 * q);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> w(0.0, 1e-3);
  DataTable t;
  t.columns = {"x"};
  double x = 0.5;
  for (int n = 0; n < 1000; ++n) {
    t.values.push_back(x);
    x = r * x * (1 - x) + w(rng);
  }
  const auto d = analyse_sections(series_from_table(t));
  EXPECT_EQ(d.gait.period, 2) << d.verdict.explanation();
  EXPECT_EQ(d.noise_floor_period, 2);
  ASSERT_TRUE(d.multipliers.estimate.ok) << d.multipliers.estimate.failure;
  EXPECT_NEAR(d.multipliers.estimate.values[0].real(), multiplier, 0.05);
  EXPECT_TRUE(d.verdict.periodic_and_stable()) << d.verdict.explanation();
}

TEST(DataAnalysis, TooFewSectionsSayHowManyTheFitNeeds) {
  const auto d = analyse_sections(walk(20, 1e-3, 0, 5));
  EXPECT_FALSE(d.multipliers.estimate.ok);
  EXPECT_NE(d.multipliers.estimate.failure.find("needs at least 30"), std::string::npos) << d.multipliers.estimate.failure;
  EXPECT_FALSE(d.verdict.periodic_and_stable());
}

TEST(DataAnalysis, NoiseFreeConvergingSectionsTakeTheirMultipliersFromTheTransient) {
  // Another simulator's sections converging from 0.01 off: 40 sections leave too few after the
  // transient for the stationary fit, and the decay of the transient gives the eigenvalues.
  const auto d = analyse_sections(walk(40, 0, 0, 9));
  EXPECT_EQ(d.gait.period, 1);
  ASSERT_TRUE(d.multipliers_from_transient) << d.verdict.explanation();
  ASSERT_TRUE(d.transient_multipliers.ok);
  EXPECT_NEAR(d.transient_multipliers.max_modulus, std::abs(eigenvalues_of_map[0]), 1e-3);
  EXPECT_TRUE(d.verdict.periodic_and_stable()) << d.verdict.explanation();
  EXPECT_NE(d.verdict.explanation().find("from the decay of the transient"), std::string::npos);
}

TEST(DataAnalysis, GivenToleranceReplacesTheEstimate) {
  DataAnalysisSettings s;
  s.tolerance = 1e-9;  // far below the noise: never periodic
  const auto d = analyse_sections(walk(300, 1e-3, 0, 6), s);
  EXPECT_FALSE(d.tolerance_from_data);
  EXPECT_EQ(d.gait.outcome, GaitOutcome::not_periodic);
}

TEST(DataTable, BadTablesGetClearErrors) {
  auto table = [](std::vector<double> values) {
    DataTable t;
    t.source = "walk.csv";
    t.columns = {"time", "x", "y"};
    t.values = std::move(values);
    return t;
  };
  auto message = [](const DataTable& t) {
    try {
      series_from_table(t);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(table({0, 1, 2, 1, std::nan(""), 3})), "walk.csv: line 3, column 'x': nan is not a finite number");
  EXPECT_EQ(message(table({0, 1, 2, 1, INFINITY, 3})), "walk.csv: line 3, column 'x': inf is not a finite number");
  EXPECT_EQ(message(table({0, 1, 2, 0, 2, 3})), "walk.csv: line 3: time 0 repeats the previous row's (times must increase strictly)");
  EXPECT_EQ(message(table({1, 1, 2, 0.5, 2, 3})),
            "walk.csv: line 3: time 0.5 is before the previous row's 1 (times must increase strictly)");
  EXPECT_EQ(message(table({0, 1, 2, 1, 1, 3})),
            "walk.csv: column 'x' is 1 in every row: a constant coordinate carries no dynamics (leave it out, e.g. with columns)");
  EXPECT_NO_THROW(series_from_table(table({0, 1, 2, 1, 1, 3}), {"y"}));
  EXPECT_THROW(series_from_table(table({0, 1, 2, 1, 1, 3}), {"z"}), std::invalid_argument);
}

TEST(DataTable, SeriesTakesTimesFromTheTimeColumn) {
  DataTable t;
  t.columns = {"x", "t"};
  t.values = {1, 0.5, 2, 1.5, 4, 2.0};
  const auto s = series_from_table(t);
  ASSERT_EQ(s.sections.size(), 3u);
  EXPECT_EQ(s.coordinates, std::vector<std::string>{"x"});
  EXPECT_EQ(s.heel_strike_times, (std::vector<double>{0.5, 1.5, 2.0}));
  EXPECT_EQ(s.step_periods, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(s.sections[2](0), 4.0);
}

}  // namespace
}  // namespace pdw::analysis

#include "analysis/gtest_periodicity.hpp"

namespace pdw::analysis {
namespace {

TEST(DataAnalysisAssertions, MeasuredSectionsAreJudgedOnTheirNoiseFloor) {
  const MeasuredSections measured(walk(500, 1e-3, 0, 8));
  EXPECT_TRUE(IsPeriodicAndStable(measured));
  EXPECT_TRUE(HasPeriod(measured, 1));
  // The same sections as a simulated walk: the 1e-6 tolerance finds no period in 1e-3 noise.
  EXPECT_FALSE(IsPeriodicAndStable(static_cast<const GaitSeries&>(measured)));
  const auto few = IsPeriodicAndStable(MeasuredSections(walk(12, 1e-3, 0, 8)));
  EXPECT_FALSE(few);
  EXPECT_NE(std::string(few.message()).find("12 sections, the analysis needs at least 31"), std::string::npos) << few.message();
}

}  // namespace
}  // namespace pdw::analysis
