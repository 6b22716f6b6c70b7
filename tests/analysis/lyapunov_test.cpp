// The largest Lyapunov exponent on systems with published values: the Henon map (a 1.4, b 0.3:
// 0.419 per iteration) and the Lorenz system (sigma 10, rho 28, beta 8/3: 0.906 per time unit),
// each within 10 %; and the pieces (mutual information, false neighbours, linear region) on
// series whose answer is known.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "analysis/lyapunov.hpp"

namespace pdw::analysis {
namespace {

std::vector<std::vector<double>> henon(int n) {
  std::vector<std::vector<double>> xy(2);
  double x = 0.1, y = 0.1;
  for (int i = 0; i < n + 100; ++i) {
    const double next = 1 - 1.4 * x * x + y;
    y = 0.3 * x;
    x = next;
    if (i >= 100) {
      xy[0].push_back(x);
      xy[1].push_back(y);
    }
  }
  return xy;
}

// RK4 at h = dt / 10, sampled every dt, after 50 time units of transient.
std::vector<std::vector<double>> lorenz(int n, double dt) {
  std::array<double, 3> s{1.0, 1.0, 1.0};
  auto f = [](const std::array<double, 3>& v) {
    return std::array<double, 3>{10 * (v[1] - v[0]), v[0] * (28 - v[2]) - v[1], v[0] * v[1] - 8.0 / 3.0 * v[2]};
  };
  const double h = dt / 10;
  std::vector<std::vector<double>> out(3);
  const int transient = static_cast<int>(50 / dt);
  for (int i = 0; i < n + transient; ++i) {
    for (int k = 0; k < 10; ++k) {
      auto add = [](std::array<double, 3> a, const std::array<double, 3>& b, double c) {
        for (int j = 0; j < 3; ++j) a[j] += c * b[j];
        return a;
      };
      const auto k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
      for (int j = 0; j < 3; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    if (i >= transient)
      for (int j = 0; j < 3; ++j) out[j].push_back(s[j]);
  }
  return out;
}

TEST(Lyapunov, HenonMapStateWithinTenPercent) {
  const auto e = largest_lyapunov_exponent(henon(5000), 1.0);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.exponent, 0.419, 0.0419) << "region " << e.region.first << ".." << e.region.last;
}

// A map's delay is one iteration (given: its mutual information has no minimum, and the 1/e rule
// picks 4, where the estimate is 0.29); the dimension comes from the false neighbours.
TEST(Lyapunov, HenonMapDelayEmbeddedWithinTenPercent) {
  LyapunovSettings settings;
  settings.delay = 1;
  const auto e = largest_lyapunov_exponent({henon(5000)[0]}, 1.0, settings);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_FALSE(e.delay_from_data);
  EXPECT_TRUE(e.dimension_from_data);
  EXPECT_NEAR(e.exponent, 0.419, 0.0419) << "dimension " << e.dimension << ", delay " << e.delay;
}

TEST(Lyapunov, LorenzStateWithinTenPercent) {
  const auto e = largest_lyapunov_exponent(lorenz(10000, 0.01), 0.01);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.exponent, 0.906, 0.0906) << "region " << e.region.first << ".." << e.region.last;
}

TEST(Lyapunov, LorenzDelayEmbeddedXWithinTenPercent) {
  const auto e = largest_lyapunov_exponent({lorenz(10000, 0.01)[0]}, 0.01);
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_NEAR(e.exponent, 0.906, 0.0906) << "dimension " << e.dimension << ", delay " << e.delay << ", region "
                                         << e.region.first << ".." << e.region.last;
}

TEST(Lyapunov, StableCycleHasNoPositiveExponent) {
  // A noisy limit cycle (a sine with 1e-3 noise): its divergence does not rise steadily, or its
  // slope is near 0.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::vector<double> x, y;
  for (int i = 0; i < 5000; ++i) {
    x.push_back(std::sin(0.05 * i) + noise(rng));
    y.push_back(std::cos(0.05 * i) + noise(rng));
  }
  const auto e = largest_lyapunov_exponent({x, y}, 0.05);
  if (e.ok) {
    EXPECT_LT(e.exponent, 0.1);
  }
}

TEST(Lyapunov, MutualInformationOfAGaussianProcessIsItsClosedForm) {
  // AR(1) with coefficient 0.8: x(n) and x(n+lag) are jointly Gaussian with correlation 0.8^lag,
  // I = -1/2 log2(1 - rho^2) bits (the 32-bin histogram's bias is ~0.01 bit at 10^5 samples).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x{0.0};
  for (int i = 0; i < 100000; ++i) x.push_back(0.8 * x.back() + noise(rng));
  const auto ami = average_mutual_information(x, 3, 32);
  ASSERT_EQ(ami.size(), 4u);
  for (int lag = 1; lag <= 3; ++lag) {
    const double rho = std::pow(0.8, lag);
    EXPECT_NEAR(ami[lag], -0.5 * std::log2(1 - rho * rho), 0.05) << "lag " << lag;
  }
  EXPECT_NEAR(mean_period({0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1}), 4.0, 1e-9);
}

TEST(Lyapunov, FalseNeighboursOfHenonVanishAtDimensionTwo) {
  const auto f = false_nearest_neighbours(henon(5000)[0], 1, 4, 2, 2000);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_GT(f[0], 0.3);  // one delay coordinate folds the attractor onto itself
  EXPECT_LT(f[1], 0.01);
}

TEST(Lyapunov, LinearRegionOfABentLineIsItsRise) {
  // y rises at 0.5 per sample from i = 10 to 60 (after a fast start), then saturates.
  std::vector<double> y;
  for (int i = 0; i <= 200; ++i) y.push_back(i < 10 ? 3.0 * i - 25.0 : i < 60 ? 5.0 + 0.5 * (i - 10) : 30.0);
  const auto r = linear_region(y, 0.2);
  // Local slopes are taken over a window of 4 samples, so the region's ends may reach a window
  // into the bends.
  EXPECT_NEAR(r.slope, 0.5, 0.005);
  EXPECT_GE(r.first, 10 - 4);
  EXPECT_LE(r.last, 60 + 4);
  EXPECT_GE(r.last - r.first, 40);
}

// A bad sample interval is shown with its digits (a tiny negative one once read "-0.000000").
TEST(Lyapunov, ATinyBadSampleIntervalIsShownWithItsDigits) {
  const auto e = largest_lyapunov_exponent(henon(100), -1e-9);
  EXPECT_FALSE(e.ok);
  EXPECT_EQ(e.failure, "sample interval -1e-09, expected > 0");
}

}  // namespace
}  // namespace pdw::analysis
