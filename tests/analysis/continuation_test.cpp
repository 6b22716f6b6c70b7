// Continuation, bifurcation location and branch switching on maps whose branches are known in
// closed form: a fold (x' = x + g - x^2), a flip (x' = -(1 + g) x + x^3, period-2 orbit
// x = +-sqrt(g)), each with a second, contracting coordinate so the section has two dimensions.
#include "analysis/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pdw::analysis {
namespace {

using Rule = std::function<Eigen::Vector2d(const Eigen::VectorXd&, double)>;

StrideMapFamily family(Rule rule, double fails_above = INFINITY) {
  StrideMapFamily f;
  f.at = [rule, fails_above](double slope) -> StrideMap {
    return [rule, slope, fails_above](const Eigen::VectorXd& x) {
      if (slope > fails_above) return StrideOutcome::fell("fell over: slope above " + std::to_string(fails_above));
      StrideOutcome o;
      o.ok = true;
      o.next = rule(x, slope);
      o.period = 1.0 + x(0);
      return o;
    };
  };
  return f;
}

// The flip map's Jacobian in closed form, for a family whose maps differentiate themselves.
Eigen::Matrix2d flip_jacobian(const Eigen::VectorXd& x, double g) {
  Eigen::Matrix2d j;
  j << -(1.0 + g) + 3.0 * x(0) * x(0), 0.0, 0.4 * x(0), 0.3;
  return j;
}

const Rule fold_rule = [](const Eigen::VectorXd& x, double g) {
  return Eigen::Vector2d(x(0) + g - x(0) * x(0), 0.5 * x(1) + 0.1 * x(0));
};
const Rule flip_rule = [](const Eigen::VectorXd& x, double g) {
  return Eigen::Vector2d(-(1.0 + g) * x(0) + x(0) * x(0) * x(0), 0.3 * x(1) + 0.2 * x(0) * x(0));
};

std::vector<double> grid(double a, double b, int n) {
  std::vector<double> s;
  for (int i = 0; i < n; ++i) s.push_back(a + (b - a) * i / n);
  s.push_back(b);
  return s;
}

SweepSettings settings(double step) {
  SweepSettings s;
  s.continuation.max_slope_step = step;
  s.continuation.max_state_step = 0.02;
  s.continuation.corrector.analysis.newton_tolerance = 1e-12;
  s.continuation.corrector.slope_difference_step = 1e-6;
  s.brute_force = false;
  return s;
}

// `family(flip_rule)` plus its differentiated maps; `plain_calls` counts the plain map's strides.
StrideMapFamily differentiated_flip_family(int* plain_calls) {
  StrideMapFamily f;
  f.at = [plain_calls](double slope) -> StrideMap {
    return [plain_calls, slope](const Eigen::VectorXd& x) {
      ++*plain_calls;
      StrideOutcome o;
      o.ok = true;
      o.next = flip_rule(x, slope);
      o.period = 1.0 + x(0);
      return o;
    };
  };
  f.differentiated = [](double slope) -> StrideMap {
    return [slope](const Eigen::VectorXd& x) {
      StrideOutcome o;
      o.ok = true;
      o.next = flip_rule(x, slope);
      o.period = 1.0 + x(0);
      o.jacobian = flip_jacobian(x, slope);
      return o;
    };
  };
  return f;
}

SweepStart start_at(double slope, Eigen::Vector2d guess) {
  return SweepStart{slope, guess, guess, {}};
}

TEST(Continuation, PassesAFoldAndLocatesIt) {
  // From x = +sqrt(0.25) at g = 0.25 down through the fold at g = 0 and back up on x = -sqrt(g).
  const auto r = sweep_slopes(family(fold_rule), grid(-0.1, 0.25, 35), start_at(0.25, {0.5, 0.1}), settings(0.01));
  ASSERT_EQ(r.branches.size(), 1u);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& fold = r.bifurcations[0];
  EXPECT_EQ(to_string(fold.kind), std::string("fold"));
  EXPECT_NEAR(fold.slope, 0.0, 1e-7);
  EXPECT_LE(fold.slope_bracket, 1e-9);
  EXPECT_NEAR(fold.multiplier.real(), 1.0, 1e-5);
  EXPECT_EQ(fold.period_before, 1);
  EXPECT_EQ(fold.period_after, 1);
  // Both halves of the parabola are on the branch, each with its analytic multiplier 1 - 2x.
  bool upper = false, lower = false;
  for (const OrbitPoint& p : r.branches[0].points) {
    ASSERT_GE(p.slope, -1e-12);
    EXPECT_NEAR(std::abs(p.x(0)), std::sqrt(p.slope), 1e-9);
    EXPECT_NEAR(p.multipliers.values.front().real(), std::max(1.0 - 2.0 * p.x(0), 0.5), 1e-5) << p.slope;
    EXPECT_EQ(p.multipliers.stable, p.x(0) > 0.0) << p.slope;
    upper |= p.x(0) > 0.4;
    lower |= p.x(0) < -0.4;
  }
  EXPECT_TRUE(upper && lower);
}

TEST(Continuation, LocatesAFlipAndFollowsThePeriodTwoBranchBornThere) {
  const auto r = sweep_slopes(family(flip_rule), grid(-0.2, 0.2, 40), start_at(-0.2, {0.01, 0.0}), settings(0.01));
  ASSERT_GE(r.bifurcations.size(), 1u);
  const Bifurcation& flip = r.bifurcations[0];
  EXPECT_EQ(to_string(flip.kind), std::string("flip"));
  EXPECT_NEAR(flip.slope, 0.0, 1e-7);
  EXPECT_EQ(flip.period_before, 1);
  EXPECT_EQ(flip.period_after, 2);
  EXPECT_NEAR(flip.multiplier.real(), -1.0, 1e-6);
  ASSERT_EQ(r.branches.size(), 2u);
  const Branch& two = r.branches[1];
  EXPECT_EQ(two.period, 2);
  EXPECT_EQ(two.parent, 0);
  ASSERT_GT(two.points.size(), 5u);
  for (std::size_t i = 1; i < two.points.size(); ++i) {
    const OrbitPoint& p = two.points[i];
    ASSERT_GT(p.slope, 0.0);
    EXPECT_NEAR(std::abs(p.x(0)), std::sqrt(p.slope), 1e-8) << p.slope;
    EXPECT_NEAR(p.orbit[1](0), -p.x(0), 1e-8);  // the two steps alternate between +-sqrt(g)
    // P^2 multiplier (1 - 2g)^2: stable.
    EXPECT_NEAR(p.multipliers.values.front().real(), (1 - 2 * p.slope) * (1 - 2 * p.slope), 1e-5);
    EXPECT_TRUE(p.multipliers.stable);
  }
  EXPECT_NEAR(two.points.back().slope, 0.2, 1e-12);  // followed to the end of the range
  // The period-1 orbit beyond the flip is unstable.
  EXPECT_FALSE(r.branches[0].points.back().multipliers.stable);
}

TEST(Continuation, ADifferentiatedFamilyGivesTheExactJacobianOfPkWithoutDifferences) {
  int plain_calls = 0;
  const StrideMapFamily exact = differentiated_flip_family(&plain_calls);
  const CorrectorSettings cs = settings(0.01).continuation.corrector;
  const Eigen::Vector2d x{0.3, 0.05};
  // Plain Newton at a fixed slope on P^2 from near the period-2 orbit at g = 0.09 (x = 0.3).
  const CorrectorResult r = correct_orbit(exact, 2, stack_state(x, 0.09), Eigen::Vector3d(0, 0, 1), cs);
  ASSERT_TRUE(r.ok) << r.failure;
  // d P^2 / dx: the chain rule over the two strides of the cycle, in closed form.
  const Eigen::Matrix2d j = flip_jacobian(r.point.orbit[1], 0.09) * flip_jacobian(r.point.orbit[0], 0.09);
  EXPECT_LT((r.point.jacobian - j).cwiseAbs().maxCoeff(), 1e-14);
  // Only the slope derivative used the plain map: 2k strides per Newton iteration, no differences in x.
  EXPECT_EQ(plain_calls, 2 * 2 * (r.point.iterations + 1));
  EXPECT_EQ(r.strides, 3 * 2 * (r.point.iterations + 1));
  // The same point and (to the differences' truncation) the same Jacobian as the differenced family.
  const CorrectorResult fd = correct_orbit(family(flip_rule), 2, stack_state(x, 0.09), Eigen::Vector3d(0, 0, 1), cs);
  ASSERT_TRUE(fd.ok) << fd.failure;
  EXPECT_LT((fd.point.x - r.point.x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fd.point.jacobian - j).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(fd.strides, r.strides);
}

TEST(Continuation, ADifferentiatedFamilyLocatesTheSameFlip) {
  int plain_calls = 0;
  const auto r = sweep_slopes(differentiated_flip_family(&plain_calls), grid(-0.2, 0.2, 40),
                              start_at(-0.2, {0.01, 0.0}), settings(0.01));
  ASSERT_GE(r.bifurcations.size(), 1u);
  EXPECT_EQ(to_string(r.bifurcations[0].kind), std::string("flip"));
  EXPECT_NEAR(r.bifurcations[0].slope, 0.0, 1e-9);
  ASSERT_EQ(r.branches.size(), 2u);
  for (std::size_t i = 1; i < r.branches[1].points.size(); ++i)
    EXPECT_NEAR(std::abs(r.branches[1].points[i].x(0)), std::sqrt(r.branches[1].points[i].slope), 1e-8);
}

TEST(Continuation, WithoutAWalkAtTheFirstSlopeTheBruteForceWalksFromTheStartSlopeUp) {
  SweepSettings s = settings(0.01);
  s.brute_force = true;
  s.brute.transient_steps = 400;  // multiplier -0.9 at the start slope
  s.brute.kept_steps = 12;
  SweepStart st = start_at(-0.1, {0.01, 0.0});
  st.walk_start = Eigen::VectorXd();
  st.walk_failure = "the walker falls at slope -0.2";
  const auto r = sweep_slopes(family(flip_rule), grid(-0.2, -0.05, 15), st, s);
  ASSERT_TRUE(r.brute_force.has_value());
  ASSERT_EQ(r.brute_force->samples.size(), 6u);  // -0.1, -0.09, ..., -0.05
  EXPECT_NEAR(r.brute_force->samples.front().slope, -0.1, 1e-12);
  EXPECT_EQ(r.brute_force->samples.front().period, 1);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("covers the slopes from the start slope -0.1 up (the walker falls at slope -0.2)"),
            std::string::npos)
      << r.notes[0];
  EXPECT_NEAR(r.branches[0].points.front().slope, -0.2, 1e-12);  // the branch still covers the whole range
}

TEST(Continuation, ABranchThatCannotBeContinuedEndsWithItsReason) {
  const auto r = sweep_slopes(family(fold_rule, 0.15), grid(0.05, 0.3, 25), start_at(0.1, {0.3, 0.0}), settings(0.01));
  ASSERT_EQ(r.branches.size(), 1u);
  const auto& ends = r.branches[0].ends;
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_NE(ends[1].find("cannot be continued beyond slope"), std::string::npos) << ends[1];
  EXPECT_NE(ends[1].find("fell over"), std::string::npos) << ends[1];
  EXPECT_LE(r.branches[0].points.back().slope, 0.15);
  EXPECT_GT(r.branches[0].points.back().slope, 0.14);
}

TEST(Continuation, NoOrbitAtTheStartIsAnError) {
  // x' = x + g - x^2 has no fixed point for g < 0.
  try {
    sweep_slopes(family(fold_rule), grid(-0.2, -0.1, 10), start_at(-0.15, {0.1, 0.0}), settings(0.01));
    FAIL() << "no exception";
  } catch (const NoOrbitAtStart& e) {
    EXPECT_NE(std::string(e.what()).find("no period-1 orbit found at slope -0.15"), std::string::npos) << e.what();
  }
}

TEST(Continuation, MaxPointsBoundsEveryBranch) {
  SweepSettings s = settings(1e-4);
  s.continuation.max_points = 7;
  const auto r = sweep_slopes(family(fold_rule), grid(0.1, 0.3, 20), start_at(0.1, {0.3, 0.0}), s);
  EXPECT_LE(r.branches[0].points.size(), 7u);
  EXPECT_NE(r.branches[0].ends[1].find("max_points = 7"), std::string::npos);
}

// The branch followed is the repelling half x = -sqrt(g) of the fold map, while the free walk
// settles onto the attracting half x = +sqrt(g): the sweep must not print both as if they agreed.
// It finds the walk's orbit from the walk itself and continues it; with no room for another
// branch it says why the disagreement stays.
SweepResult repelling_start(int max_branches) {
  SweepSettings s = settings(0.01);
  s.brute_force = true;
  s.brute.transient_steps = 60;
  s.brute.kept_steps = 16;
  s.brute.analysis.periodicity_tolerance = 1e-9;
  s.max_branches = max_branches;
  const SweepStart start{0.2, Eigen::Vector2d(-std::sqrt(0.2), -0.2 * std::sqrt(0.2)), Eigen::Vector2d(0.45, 0.0), {}};
  return sweep_slopes(family(fold_rule), grid(0.1, 0.3, 20), start, s);
}

TEST(Continuation, ABruteForceGaitNoBranchHasIsFoundFromTheWalk) {
  const auto r = repelling_start(32);
  ASSERT_TRUE(r.brute_force);
  ASSERT_EQ(r.brute_force->samples.size(), 21u);
  for (const OrbitPoint& p : r.branches[0].points) EXPECT_LT(p.x(0), 0.0);  // the repelling half
  ASSERT_EQ(r.disagreements.size(), 1u);
  const Disagreement& d = r.disagreements[0];
  EXPECT_EQ(d.period, 1);
  EXPECT_EQ(d.samples, 21);
  EXPECT_DOUBLE_EQ(d.from, 0.1);
  EXPECT_DOUBLE_EQ(d.to, 0.3);
  ASSERT_EQ(d.resolved_by, 1) << d.detail;
  const Branch& found = r.branches[1];
  EXPECT_NE(found.origin.find("free walk settled onto"), std::string::npos) << found.origin;
  for (const OrbitPoint& p : found.points) {
    EXPECT_NEAR(p.x(0), std::sqrt(p.slope), 1e-9);
    EXPECT_TRUE(p.multipliers.stable);
  }
  for (const AttractorSample& a : r.brute_force->samples) EXPECT_TRUE(stable_at(found, a.slope)) << a.slope;
}

TEST(Continuation, ADisagreementThatCannotBeResolvedSaysWhy) {
  const auto r = repelling_start(1);
  ASSERT_EQ(r.branches.size(), 1u);
  ASSERT_EQ(r.disagreements.size(), 1u);
  EXPECT_FALSE(r.disagreements[0].resolved());
  EXPECT_NE(r.disagreements[0].detail.find("not resolved: max_branches reached"), std::string::npos)
      << r.disagreements[0].detail;
}

}  // namespace
}  // namespace pdw::analysis
