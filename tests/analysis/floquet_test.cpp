#include "analysis/floquet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pdw::analysis {
namespace {

TEST(Floquet, SortsByModulusAndPinsConstraintZeros) {
  Eigen::Matrix3d j = Eigen::Vector3d(0.2, -0.9, 1e-9).asDiagonal();
  const auto m = floquet_multipliers(j, {});
  ASSERT_TRUE(m.ok);
  EXPECT_DOUBLE_EQ(m.values[0].real(), -0.9);
  EXPECT_DOUBLE_EQ(m.values[1].real(), 0.2);
  EXPECT_EQ(m.pinned, (std::vector<bool>{false, false, true}));
  EXPECT_DOUBLE_EQ(m.max_modulus, 0.9);
  EXPECT_TRUE(m.stable);
}

TEST(Floquet, AMultiplierOutsideTheUnitCircleIsUnstable) {
  Eigen::Matrix2d j = Eigen::Vector2d(1.03, 0.5).asDiagonal();
  const auto m = floquet_multipliers(j, {});
  EXPECT_FALSE(m.stable);
  EXPECT_DOUBLE_EQ(m.max_modulus, 1.03);
}

TEST(Floquet, NonFiniteJacobianIsAFailureNotACrash) {
  Eigen::Matrix2d j = Eigen::Matrix2d::Identity();
  j(0, 1) = std::nan("");
  const auto m = floquet_multipliers(j, {});
  EXPECT_FALSE(m.ok);
  EXPECT_FALSE(m.stable);
  EXPECT_FALSE(m.failure.empty());
}

std::vector<Eigen::VectorXd> orbit(const Eigen::MatrixXd& a, Eigen::VectorXd delta, const Eigen::VectorXd& c, int n) {
  std::vector<Eigen::VectorXd> x;
  for (int i = 0; i < n; ++i, delta = a * delta) x.push_back(c + delta);
  return x;
}

TEST(Floquet, LeastSquaresRecoversAComplexPairFromALinearTransient) {
  Eigen::Matrix2d a;
  a << 0.3, -0.6, 0.5, 0.1;  // eigenvalues 0.2 +- 0.5385i
  const Eigen::Vector2d c(1.0, 2.0);
  const auto x = orbit(a, Eigen::Vector2d(0.01, -0.02), c, 30);
  const auto e = estimate_multipliers(x, 1, c, 1e-15, {});
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_EQ(e.rank, 2);
  const std::complex<double> expected(0.2, std::sqrt(0.3 - 0.01));
  // The last deviations (~1e-10 around c ~ 1) carry rounding of ~1e-6 relative: 1e-8 is rounding.
  EXPECT_NEAR(std::abs(e.values[0] - expected), 0.0, 1e-8);
  EXPECT_NEAR(std::abs(e.values[1] - std::conj(expected)), 0.0, 1e-8);
}

TEST(Floquet, LeastSquaresFitsOnlyTheSubspaceTheDeviationsSpan) {
  // A slaved coordinate (y = 2 x after every step) leaves the deviations on a line.
  Eigen::Matrix2d a;
  a << 0.6, 0.0, 1.2, 0.0;
  const auto x = orbit(a, Eigen::Vector2d(0.01, 0.02), Eigen::Vector2d::Zero(), 25);
  const auto e = estimate_multipliers(x, 1, Eigen::Vector2d::Zero(), 1e-15, {});
  ASSERT_TRUE(e.ok) << e.failure;
  EXPECT_EQ(e.rank, 1);
  EXPECT_NEAR(e.values[0].real(), 0.6, 1e-9);
}

TEST(Floquet, LeastSquaresIgnoresDeviationsUnderTheNoiseFloor) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> noise(-1e-9, 1e-9);
  Eigen::Matrix2d a = Eigen::Vector2d(0.5, -0.4).asDiagonal();
  auto x = orbit(a, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d::Zero(), 60);
  for (auto& s : x) s += Eigen::Vector2d(noise(rng), noise(rng));
  const auto e = estimate_multipliers(x, 1, Eigen::Vector2d::Zero(), 1e-9, {});
  ASSERT_TRUE(e.ok) << e.failure;
  // Deviations down to 10x the noise are used: agreement within the noise, a few 1e-4.
  EXPECT_NEAR(e.values[0].real(), 0.5, 3e-3);
  EXPECT_NEAR(e.values[1].real(), -0.4, 3e-3);
  EXPECT_LE(e.samples, AnalysisSettings{}.lsq_max_pairs);
}

TEST(Floquet, LeastSquaresNeedsATransient) {
  const std::vector<Eigen::VectorXd> x(10, Eigen::Vector2d(1.0, 1.0));
  const auto e = estimate_multipliers(x, 1, Eigen::Vector2d(1.0, 1.0), 0.0, {});
  EXPECT_FALSE(e.ok);
  EXPECT_FALSE(e.failure.empty());
}

// A converged round-foot walker's noise floor is ~5.6e-16: the message gives the floor it used in
// significant digits (10 x the rounding of the reference, 1e-14 here), never "(0.000000)".
TEST(Floquet, TheNoiseFloorInTheMessageIsShownInSignificantDigits) {
  const std::vector<Eigen::VectorXd> x(10, Eigen::Vector2d(1.0, 1.0));
  const auto e = estimate_multipliers(x, 1, Eigen::Vector2d(1.0, 1.0), 5.6e-16, {});
  EXPECT_EQ(e.failure, "fewer than 2 transient steps above the noise floor (1e-14)");
}

TEST(Floquet, SettingsRefusedWithTheirValueInSignificantDigits) {
  AnalysisSettings s;
  s.finite_difference_step = -1e-9;
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "analysis settings: finite_difference_step = -1e-09, expected > 0");
  }
}

}  // namespace
}  // namespace pdw::analysis
