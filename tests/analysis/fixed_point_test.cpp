// Newton + finite differences on maps whose fixed points and multipliers are known in closed form.
#include "analysis/fixed_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "analysis/floquet.hpp"
#include "analysis/periodic_orbit.hpp"
#include "shared/stride_maps.hpp"

namespace pdw::analysis {
namespace {

using pdw_test::ok_map;

Eigen::VectorXd v(std::initializer_list<double> values) {
  Eigen::VectorXd x(values.size());
  int i = 0;
  for (double value : values) x(i++) = value;
  return x;
}

// periodic_orbit is Newton and the multipliers of the Jacobian it ends with: on P^2 of a linear map
// the fixed point and the squares of its eigenvalues; a map that fails names the period and why.
TEST(PeriodicOrbit, IsNewtonOnPkAndTheMultipliersOfItsJacobian) {
  Eigen::Matrix2d a;
  a << 0.5, 0.2, 0.0, -0.3;
  const Eigen::Vector2d c(1.0, -2.0);
  const auto map = ok_map([=](const Eigen::VectorXd& x) -> Eigen::VectorXd { return a * (x - c) + c; });
  const PeriodicOrbit o = periodic_orbit(map, v({3.0, 4.0}), 2, {});
  ASSERT_TRUE(o.found()) << o.failure;
  EXPECT_EQ(o.failure, "");
  EXPECT_NEAR((o.newton.fixed_point - c).lpNorm<Eigen::Infinity>(), 0.0, 1e-12);
  const FixedPointResult r = find_fixed_point(map, v({3.0, 4.0}), 2, {});
  EXPECT_EQ(o.newton.fixed_point, r.fixed_point);
  EXPECT_EQ(o.multipliers.max_modulus, floquet_multipliers(r.jacobian, {}).max_modulus);
  EXPECT_NEAR(o.multipliers.max_modulus, 0.25, 1e-9);  // 0.5^2

  const StrideMap falls = [](const Eigen::VectorXd&) { return StrideOutcome::fell("fell forward"); };
  const PeriodicOrbit none = periodic_orbit(falls, v({3.0, 4.0}), 3, {});
  EXPECT_FALSE(none.found());
  EXPECT_EQ(none.failure, "no period-3 orbit: " + none.newton.failure);
  EXPECT_NE(none.newton.failure.find("fell forward"), std::string::npos) << none.newton.failure;
}

TEST(FixedPoint, LinearMapWithRealEigenvalues) {
  Eigen::Matrix2d a;
  a << 0.5, 0.2, 0.0, -0.3;  // eigenvalues 0.5, -0.3
  const Eigen::Vector2d c(1.0, -2.0);
  const auto map = ok_map([=](const Eigen::VectorXd& x) -> Eigen::VectorXd { return a * (x - c) + c; });
  const auto r = find_fixed_point(map, v({3.0, 4.0}), 1, {});
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_NEAR((r.fixed_point - c).lpNorm<Eigen::Infinity>(), 0.0, 1e-12);
  const auto m = floquet_multipliers(r.jacobian, {});
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(m.values[0].real(), 0.5, 1e-9);
  EXPECT_NEAR(m.values[1].real(), -0.3, 1e-9);
  EXPECT_TRUE(m.stable);
  EXPECT_LE(r.iterations, 2);  // linear: one Newton step, plus one for the rounding of the differences
  EXPECT_EQ(r.strides, (r.iterations + 1) * (1 + 4));  // each iteration: P(x) and a 4-stride Jacobian
}

TEST(FixedPoint, RotationGivesAComplexPair) {
  const double radius = 0.8, angle = 0.7;
  Eigen::Matrix2d a;
  a << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  a *= radius;
  const auto map = ok_map([=](const Eigen::VectorXd& x) -> Eigen::VectorXd { return a * x; });
  const auto r = find_fixed_point(map, v({0.3, 0.1}), 1, {});
  ASSERT_TRUE(r.converged) << r.failure;
  const auto m = floquet_multipliers(r.jacobian, {});
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(std::abs(m.values[0] - std::polar(radius, angle)), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(m.values[1] - std::polar(radius, -angle)), 0.0, 1e-9);
  EXPECT_NEAR(m.max_modulus, radius, 1e-9);
}

TEST(FixedPoint, HenonMapSaddle) {
  const double a = 1.4, b = 0.3;
  const auto map = ok_map([=](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return v({1.0 - a * x(0) * x(0) + x(1), b * x(0)});
  });
  const double xs = (-(1.0 - b) + std::sqrt((1.0 - b) * (1.0 - b) + 4.0 * a)) / (2.0 * a);
  const auto r = find_fixed_point(map, v({0.5, 0.2}), 1, {});
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_NEAR(r.fixed_point(0), xs, 1e-12);
  EXPECT_NEAR(r.fixed_point(1), b * xs, 1e-12);
  // Jacobian [[-2 a x*, 1], [b, 0]]: lambda = -a x* +- sqrt(a^2 x*^2 + b).
  const double root = std::sqrt(a * a * xs * xs + b);
  const auto m = floquet_multipliers(r.jacobian, {});
  EXPECT_NEAR(m.values[0].real(), -a * xs - root, 1e-8);
  EXPECT_NEAR(m.values[1].real(), -a * xs + root, 1e-8);
  EXPECT_FALSE(m.stable);
}

TEST(FixedPoint, LogisticPeriodTwoOrbitOfTheTwoFoldMap) {
  const double r = 3.2;
  const auto map = ok_map([=](const Eigen::VectorXd& x) -> Eigen::VectorXd { return v({r * x(0) * (1 - x(0))}); });
  const double high = (r + 1 + std::sqrt((r + 1) * (r - 3))) / (2 * r);
  const auto result = find_fixed_point(map, v({0.79}), 2, {});
  ASSERT_TRUE(result.converged) << result.failure;
  EXPECT_NEAR(result.fixed_point(0), high, 1e-12);
  EXPECT_DOUBLE_EQ(result.cycle_time, 2.0);
  const auto m = floquet_multipliers(result.jacobian, {});
  EXPECT_NEAR(m.values[0].real(), -r * r + 2 * r + 4, 1e-8);  // 0.16
}

TEST(FixedPoint, AFailingStrideEndsTheSearchWithItsReason) {
  const StrideMap map = [](const Eigen::VectorXd& x) {
    if (x(0) > 1.0) return StrideOutcome::fell("fell forward");
    StrideOutcome o;
    o.ok = true;
    o.next = 2.0 * x;
    return o;
  };
  const auto r = find_fixed_point(map, v({1.5}), 1, {});
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("fell forward"), std::string::npos) << r.failure;
}

TEST(FixedPoint, AFiniteDifferenceStrideThatFailsIsRetakenWithASmallerStep) {
  // The walker "blows up" 1e-4 or more off x = 0 in the second coordinate: the default step 1e-3
  // and its first retry 2.5e-4 fail, 6.25e-5 works.
  const StrideMap map = [](const Eigen::VectorXd& x) {
    if (std::abs(x(1)) >= 1e-4) return StrideOutcome::fell("mechanical energy rose by 4610 M|g|L");
    StrideOutcome o;
    o.ok = true;
    o.next = v({0.5 * x(0), 0.25 * x(1)});
    return o;
  };
  AnalysisSettings s;
  s.finite_difference_step = 1e-3;
  const auto j = finite_difference_jacobian(map, v({0.0, 0.0}), 1, s);
  ASSERT_TRUE(j.ok) << j.failure;
  EXPECT_NEAR(j.jacobian(1, 1), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(j.steps[0], 1e-3);
  EXPECT_DOUBLE_EQ(j.steps[1], 1e-3 / 16);
  s.finite_difference_retries = 1;
  const auto fails = finite_difference_jacobian(map, v({0.0, 0.0}), 1, s);
  EXPECT_FALSE(fails.ok);
  EXPECT_NE(fails.failure.find("coordinate 1 at steps 0.001, 0.00025"), std::string::npos) << fails.failure;
  EXPECT_NE(fails.failure.find("4610"), std::string::npos) << fails.failure;
}

TEST(FixedPoint, ASectionConstraintPinsAMultiplierAtZero) {
  // The second coordinate is slaved to the first after every step, as phi = 2 theta is.
  const auto map = ok_map([](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return v({0.5 * x(0) + 0.1 * x(1) + 0.2, 2.0 * (0.5 * x(0) + 0.1 * x(1) + 0.2)});
  });
  const auto r = find_fixed_point(map, v({0.0, 0.0}), 1, {});
  ASSERT_TRUE(r.converged) << r.failure;
  const auto m = floquet_multipliers(r.jacobian, {});
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.pinned_count(), 1);
  EXPECT_NEAR(m.values[0].real(), 0.7, 1e-9);  // 0.5 + 0.1 * 2 along the constraint
  EXPECT_NEAR(m.max_modulus, 0.7, 1e-9);
}

TEST(FixedPoint, ForwardDifferencesAlsoRecoverALinearMap) {
  AnalysisSettings s;
  s.central_differences = false;
  const auto map = ok_map([](const Eigen::VectorXd& x) -> Eigen::VectorXd { return v({0.25 * x(0) + 1.0}); });
  const auto r = find_fixed_point(map, v({0.0}), 1, s);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_NEAR(r.fixed_point(0), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.jacobian(0, 0), 0.25, 1e-9);
}

// The Hénon map returning its own Jacobian, as an exact model's differentiated stride map does.
StrideMap differentiated_henon(double a, double b, int* calls) {
  return [=](const Eigen::VectorXd& x) {
    ++*calls;
    StrideOutcome o;
    o.ok = true;
    o.next = v({1.0 - a * x(0) * x(0) + x(1), b * x(0)});
    o.jacobian.resize(2, 2);
    o.jacobian << -2.0 * a * x(0), 1.0, b, 0.0;
    o.period = 1.0;
    return o;
  };
}

TEST(FixedPoint, AnExactJacobianReplacesTheFiniteDifferences) {
  const double a = 1.4, b = 0.3;
  int exact_calls = 0, plain_calls = 0;
  const StrideMap exact = differentiated_henon(a, b, &exact_calls);
  const StrideMap plain = [&](const Eigen::VectorXd& x) {
    ++plain_calls;
    StrideOutcome o = exact(x);
    o.jacobian.resize(0, 0);
    return o;
  };
  const auto r = find_fixed_point(plain, v({0.5, 0.2}), 2, {}, &exact);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_EQ(r.jacobian_method, JacobianMethod::exact);
  EXPECT_EQ(plain_calls, 0);                       // no finite differences
  EXPECT_EQ(r.strides, 2 * (r.iterations + 1));    // one differentiated P^2 per iteration
  // The chained Jacobian of P^2 equals the finite-difference one.
  const auto fd = finite_difference_jacobian(plain, r.fixed_point, 2, {});
  ASSERT_TRUE(fd.ok);
  EXPECT_LT((fd.jacobian - r.jacobian).lpNorm<Eigen::Infinity>(), 1e-8);
  const Eigen::VectorXd x = r.fixed_point;
  Eigen::Matrix2d j1, j2;
  const Eigen::VectorXd y = exact(x).next;
  j1 << -2.0 * a * x(0), 1.0, b, 0.0;
  j2 << -2.0 * a * y(0), 1.0, b, 0.0;
  EXPECT_LT((r.jacobian - j2 * j1).lpNorm<Eigen::Infinity>(), 1e-15);
}

TEST(FixedPoint, ADifferentiatedMapWithoutAJacobianIsAFailureNotASilentFallback) {
  const StrideMap map = ok_map([](const Eigen::VectorXd& x) -> Eigen::VectorXd { return 0.5 * x; });
  const auto r = find_fixed_point(map, v({1.0}), 1, {}, &map);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("no Jacobian"), std::string::npos) << r.failure;
  const auto j = exact_jacobian(map, v({1.0}), 1);
  EXPECT_FALSE(j.ok);
  EXPECT_NE(j.failure.find("no 1x1 Jacobian"), std::string::npos) << j.failure;
}

}  // namespace
}  // namespace pdw::analysis
