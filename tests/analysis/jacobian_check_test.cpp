// The finite-difference multipliers are checked at a quarter of the step: on a map whose central
// difference is known in closed form, a step past its linear range is caught and no stability is
// claimed, a step inside passes, and an exact Jacobian is not checked at all.
#include "analysis/jacobian_check.hpp"

#include <gtest/gtest.h>

#include "analysis/gait_analysis.hpp"
#include "analysis/verdict.hpp"

namespace pdw::analysis {
namespace {

// P(x) = 0.9 x + 20 x^3: fixed point 0, multiplier 0.9.  Its central difference at step h is
// 0.9 + 20 h^2 exactly: 1.1 at h = 0.1 (an "unstable" gait), 0.9125 at h / 4.  The walk of 300
// steps from 1e-3 ends within 1e-16 of the fixed point, so Newton stops at once whatever the
// Jacobian (a wrong one would send it away).
StrideOutcome cubic_stride(const Eigen::VectorXd& x, bool with_jacobian) {
  StrideOutcome o;
  o.ok = true;
  o.next = Eigen::VectorXd::Constant(1, 0.9 * x(0) + 20.0 * x(0) * x(0) * x(0));
  o.period = 1.0;
  if (with_jacobian) o.jacobian = Eigen::MatrixXd::Constant(1, 1, 0.9 + 60.0 * x(0) * x(0));
  return o;
}
const StrideMap cubic = [](const Eigen::VectorXd& x) { return cubic_stride(x, false); };
const StrideMap cubic_exact = [](const Eigen::VectorXd& x) { return cubic_stride(x, true); };

GaitAnalysis analysed(double fd_step, const StrideMap* exact = nullptr) {
  AnalysisSettings s;
  s.finite_difference_step = fd_step;
  return analyse_gait(iterate_stride_map(cubic, Eigen::VectorXd::Constant(1, 1e-3), 300, {"x"}), &cubic, s, exact);
}

TEST(JacobianCheck, AStepPastTheLinearRangeGivesUnreliableMultipliersAndNoStabilityVerdict) {
  const GaitAnalysis r = analysed(0.1);
  ASSERT_EQ(r.outcome, GaitOutcome::periodic);
  ASSERT_TRUE(r.multipliers && r.multipliers->ok);
  EXPECT_NEAR(r.multipliers->max_modulus, 1.1, 1e-9);  // what the step gives, reported as it is
  ASSERT_TRUE(r.jacobian_check);
  const JacobianCheck& c = *r.jacobian_check;
  EXPECT_DOUBLE_EQ(c.step, 0.1);
  EXPECT_DOUBLE_EQ(c.check_step, 0.025);
  EXPECT_NEAR(c.check_max_modulus, 0.9125, 1e-9);
  EXPECT_NEAR(c.multiplier_difference, 0.1875, 1e-9);
  EXPECT_FALSE(c.reliable);
  EXPECT_FALSE(r.multipliers_reliable());
  EXPECT_FALSE(r.stability_known);
  EXPECT_TRUE(r.inconsistency.empty()) << r.inconsistency;  // unreliable first: nothing to contradict
  const PeriodicityVerdict v = judge(r);
  EXPECT_FALSE(v.stable);
  const std::string why = v.explanation();
  EXPECT_NE(why.find("multipliers unreliable, no stability verdict"), std::string::npos) << why;
  EXPECT_NE(why.find("1.1 at difference step 0.1, 0.912 at 0.025"), std::string::npos) << why;
  EXPECT_EQ(why.find("unstable:"), std::string::npos) << why;
  EXPECT_EQ(why.find("stable:"), std::string::npos) << why;
}

TEST(JacobianCheck, AStepInsideTheLinearRangePasses) {
  const GaitAnalysis r = analysed(1e-3);
  ASSERT_TRUE(r.jacobian_check);
  EXPECT_NEAR(r.jacobian_check->max_modulus, 0.9 + 20e-6, 1e-9);
  EXPECT_NEAR(r.jacobian_check->multiplier_difference, 20e-6 * 15.0 / 16.0, 1e-9);
  EXPECT_TRUE(r.multipliers_reliable());
  EXPECT_TRUE(judge(r).stable);
  EXPECT_EQ(r.jacobian_check->strides, 2);  // one more central-difference Jacobian of a 1-D map
}

// Agreeing within the tolerance is not enough when the two lie on either side of 1.
TEST(JacobianCheck, MultipliersEitherSideOfOneAreUnreliableHoweverClose) {
  AnalysisSettings s;
  s.finite_difference_step = 0.075;  // 0.9 + 20 h^2 = 1.0125; at h / 4, 0.90703
  s.jacobian_check_tolerance = 0.5;
  const GaitSeries series = iterate_stride_map(cubic, Eigen::VectorXd::Constant(1, 1e-3), 300, {"x"});
  const GaitAnalysis r = analyse_gait(series, &cubic, s);
  ASSERT_TRUE(r.jacobian_check);
  EXPECT_LT(r.jacobian_check->multiplier_difference, 0.5);
  EXPECT_FALSE(r.multipliers_reliable());
  EXPECT_NE(r.jacobian_check->detail().find("either side of 1"), std::string::npos) << r.jacobian_check->detail();
}

TEST(JacobianCheck, AnExactJacobianIsNotChecked) {
  const GaitAnalysis r = analysed(0.1, &cubic_exact);
  EXPECT_FALSE(r.jacobian_check);
  EXPECT_TRUE(r.multipliers_reliable());
  EXPECT_TRUE(judge(r).stable);
}

}  // namespace
}  // namespace pdw::analysis
