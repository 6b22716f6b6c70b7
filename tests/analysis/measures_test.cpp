// The measures users compare walkers by (gait sensitivity norm, mean first-passage time, basin
// size) on toy maps whose answers are closed forms: a linear map x -> A x + b gamma, whose
// step-down response is A^k b delta, and a fall that comes with a known probability per step.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/first_passage_chain.hpp"
#include "analysis/first_passage_monte_carlo.hpp"
#include "analysis/gait_sensitivity.hpp"
#include "analysis/random_slope.hpp"
#include "analysis/section_basin.hpp"

namespace pdw::analysis {
namespace {

// x' = A x + b gamma; step time t0 + c.x + e gamma, step length s0 + d.x + f gamma.  A stride on
// a slope above `fall_above` fails, whatever the state.
struct LinearWalker {
  Eigen::Matrix2d a{{0.5, 0.2}, {-0.3, 0.4}};
  Eigen::Vector2d b{1.0, 2.0}, c{0.3, -0.1}, d{0.2, 0.5};
  double t0 = 1.0, e = 0.7, s0 = 0.5, f = -0.4;
  double fall_above = INFINITY;

  StrideMap at(double gamma) const {
    return [*this, gamma](const Eigen::VectorXd& x) {
      if (gamma > fall_above) return StrideOutcome::fell("slope too steep");
      StrideOutcome o;
      o.ok = true;
      o.next = a * x + b * gamma;
      o.period = t0 + c.dot(x) + e * gamma;
      o.step_length = s0 + d.dot(x) + f * gamma;
      return o;
    };
  }
  StrideMapFamily family() const {
    return {[*this](double g) { return at(g); }, {}};
  }
  Eigen::VectorXd fixed_point(double gamma) const { return (Eigen::Matrix2d::Identity() - a).inverse() * b * gamma; }
};

// sum_k (v . A^k b)^2 = v' W v with W = A W A' + b b' (the discrete Lyapunov equation), solved by
// Kronecker products: an oracle independent of iterating the map.
double response_sum(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& v) {
  Eigen::Matrix4d kron;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) kron.block<2, 2>(2 * i, 2 * j) = a(i, j) * a;
  const Eigen::Matrix2d bb = b * b.transpose();
  const Eigen::Vector4d w = (Eigen::Matrix4d::Identity() - kron).inverse() * Eigen::Map<const Eigen::Vector4d>(bb.data());
  return v.dot(Eigen::Map<const Eigen::Matrix2d>(w.data()) * v);
}

TEST(GaitSensitivity, LinearMapMatchesTheLyapunovClosedForm) {
  const LinearWalker w;
  const double gamma = 0.1, h = 1e-3;
  const Eigen::VectorXd x = w.fixed_point(gamma);
  const double length = w.at(gamma)(x).step_length;
  const double delta = step_down_slope_change(gamma, length, h);
  EXPECT_NEAR(length * std::sin(delta) / std::cos(gamma), h, 1e-15);
  const GaitSensitivity g = gait_sensitivity(w.at(gamma), {x}, slope_step(w.family(), gamma, delta), h);
  ASSERT_TRUE(g.ok) << g.failure;
  ASSERT_TRUE(g.step_length_known);
  const double expected =
      delta / h * std::sqrt(w.e * w.e + w.f * w.f + response_sum(w.a, w.b, w.c) + response_sum(w.a, w.b, w.d));
  EXPECT_NEAR(g.norm, expected, 1e-8 * expected);
  // The first step's response is the slope's own effect on that step: e delta / h and f delta / h.
  EXPECT_NEAR(g.responses[0].step_time[0], w.e * delta / h, 1e-9);
  EXPECT_NEAR(g.responses[0].step_length[0], w.f * delta / h, 1e-9);
  EXPECT_TRUE(g.responses[0].decayed);
}

TEST(GaitSensitivity, AFallIsSaidAndNoNormClaimed) {
  LinearWalker w;
  w.fall_above = 0.1005;
  const double gamma = 0.1;
  const GaitSensitivity g = gait_sensitivity(w.at(gamma), {w.fixed_point(gamma)}, slope_step(w.family(), gamma, 0.001), 1e-3);
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(g.responses[0].fell);
  EXPECT_NE(g.failure.find("slope too steep"), std::string::npos) << g.failure;
}

TEST(GaitSensitivity, BadInputIsRefusedNamingIt) {
  const LinearWalker w;
  const Eigen::VectorXd x = w.fixed_point(0.1);
  const Disturbance d = slope_step(w.family(), 0.1, 0.01);
  EXPECT_THROW(gait_sensitivity(w.at(0.1), {}, d, 1e-3), std::invalid_argument);
  try {
    gait_sensitivity(w.at(0.1), {x}, d, -1e-3);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("height -0.001"), std::string::npos) << e.what();
  }
  EXPECT_THROW(step_down_slope_change(0.1, 0.5, 0.6), std::invalid_argument);  // more than a step can drop
  EXPECT_THROW(step_down_slope_change(0.1, NAN, 0.01), std::invalid_argument);
}

TEST(RandomSlope, BinsSumToOneAndDrawsAreDeterministic) {
  const RandomSlope s{0.1, 0.02};
  double sum = 0, mean = 0;
  for (const SlopeBin& b : discretise(s, 21, 4.0)) sum += b.probability, mean += b.probability * b.slope;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(mean, 0.1, 1e-15);  // symmetric bins
  SlopeDraws a(s, 7), b(s, 7), c(s, 8);
  double first_a = a.next(), first_c = c.next(), m = first_a, m2 = first_a * first_a;
  EXPECT_EQ(first_a, b.next());
  EXPECT_NE(first_a, first_c);
  for (int i = 1; i < 20000; ++i) {
    const double v = a.next();
    m += v, m2 += v * v;
  }
  m /= 20000, m2 /= 20000;
  EXPECT_NEAR(m, 0.1, 4 * 0.02 / std::sqrt(20000.0));
  EXPECT_NEAR(std::sqrt(m2 - m * m), 0.02, 0.02 * 0.03);
  EXPECT_THROW(discretise({0.1, 0.0}, 21, 4.0), std::invalid_argument);
  EXPECT_THROW(discretise(s, 0, 4.0), std::invalid_argument);
}

// A fall with probability p per step whatever the state: the MFPT is 1 / p (steps, the falling one
// included), the chain's lambda_2 is 1 - p over a mesh of many cells.
TEST(FirstPassage, ChainAndMonteCarloMatchAStateIndependentFall) {
  LinearWalker w;
  const RandomSlope slope{0.1, 0.01};
  w.fall_above = 0.1 + 0.01 * 1.5;  // between bin centres, so that the chain's p is a sum of whole bins
  MarkovChainSettings cs;
  cs.slope_bins = 20;  // bin edges at 0.4 sigma: 1.5 sigma lies inside the bin [1.2, 1.6]
  cs.cell_widths = Eigen::Vector2d(0.002, 0.004);
  double p_chain = 0;
  for (const SlopeBin& b : discretise(slope, cs.slope_bins, cs.span))
    if (b.slope > w.fall_above) p_chain += b.probability;
  const Eigen::VectorXd x = w.fixed_point(0.1);
  const FirstPassageChain c = first_passage_chain(w.family(), x, slope, cs);
  EXPECT_GT(c.cells, 50u);
  ASSERT_TRUE(c.converged);
  EXPECT_NEAR(c.escape, p_chain, 1e-12);
  EXPECT_NEAR(c.mfpt_eigenvalue, 1 / p_chain, 1e-9 / p_chain);
  EXPECT_NEAR(c.mfpt_start, 1 / p_chain, 1e-9 / p_chain);

  const double p = 0.5 * std::erfc(1.5 / std::numbers::sqrt2);  // the exact normal tail
  MonteCarloSettings ms;
  ms.walks = 400;
  ms.max_steps = 100;
  const FirstPassageMonteCarlo m = first_passage_monte_carlo(w.family(), x, slope, ms);
  EXPECT_GT(m.falls, 300);
  EXPECT_LT(m.lower, 1 / p);
  EXPECT_GT(m.upper, 1 / p);
  EXPECT_LT(m.upper / m.lower, 1.3);
  const FirstPassageMonteCarlo again = first_passage_monte_carlo(w.family(), x, slope, ms);
  EXPECT_EQ(again.steps, m.steps);
  EXPECT_EQ(again.falls, m.falls);
}

TEST(FirstPassage, NoFallGivesALowerBoundAndAnInfiniteChain) {
  const LinearWalker w;
  MarkovChainSettings cs;
  cs.cell_widths = Eigen::Vector2d(0.01, 0.02);
  const FirstPassageChain c = first_passage_chain(w.family(), w.fixed_point(0.1), {0.1, 0.01}, cs);
  EXPECT_TRUE(std::isinf(c.mfpt_eigenvalue));
  EXPECT_TRUE(std::isinf(c.mfpt_start));
  const FirstPassageMonteCarlo m = first_passage_monte_carlo(w.family(), w.fixed_point(0.1), {0.1, 0.01}, {10, 100, 1, 0.95});
  EXPECT_EQ(m.falls, 0);
  EXPECT_TRUE(std::isinf(m.upper));
  EXPECT_NEAR(m.lower, 2 * 1000 / 5.991464547107979, 1e-9);  // chi2_2(0.95) = -2 ln 0.05
}

// The MeshTooLarge message of a chain on the linear walker with these settings ("" if none).
std::string refusal(const MarkovChainSettings& cs) {
  try {
    first_passage_chain(LinearWalker{}.family(), LinearWalker{}.fixed_point(0.1), {0.1, 0.01}, cs);
  } catch (const MeshTooLarge& e) {
    return e.what();
  }
  return "";
}

TEST(FirstPassage, AMeshTooLargeIsRefusedSayingSo) {
  MarkovChainSettings cs;
  cs.cell_widths = Eigen::Vector2d(1e-6, 1e-6);
  cs.max_cells = 100;
  EXPECT_NE(refusal(cs).find("reached 100 cells"), std::string::npos) << refusal(cs);
  cs.max_cells = 100000000;
  EXPECT_NE(refusal(cs).find("MB allowed"), std::string::npos) << refusal(cs);
  cs.cell_widths = Eigen::Vector2d(0.01, 0.0);
  EXPECT_THROW(refusal(cs), std::invalid_argument);
}

// x' = x^2 on the line (a stride fails once |x| > 10): the fixed point 0 attracts exactly (-1, 1).
// In a box of half-width 2 the share converging is 1/2; on a constrained plane (y' = 0 always)
// the box spans x only.
TEST(SectionBasin, ShareOfAnIntervalOfAttractionAndTheFreeDirectionsOnly) {
  const StrideMap map = [](const Eigen::VectorXd& v) {
    if (std::abs(v(0)) > 10) return StrideOutcome::fell("diverged");
    StrideOutcome o;
    o.ok = true;
    o.next = Eigen::Vector2d(v(0) * v(0) + 0.0 * v(1), 0.0);
    return o;
  };
  SectionBasinSettings s;
  s.half_width = 2.0;
  s.samples = 2000;
  const Eigen::Matrix2d jacobian{{1e-3, 0.0}, {0.0, 0.0}};  // any nonzero x-row: x is the one free direction
  const SectionBasin b = section_basin(map, {Eigen::Vector2d::Zero()}, jacobian, s);
  EXPECT_EQ(b.dimension, 1);
  EXPECT_NEAR(std::abs(b.directions(0, 0)), 1.0, 1e-15);
  EXPECT_EQ(b.converged + b.fell + b.undecided, 2000);
  EXPECT_LT(b.lower, 0.5);
  EXPECT_GT(b.upper, 0.5);
  EXPECT_LT(b.upper - b.lower, 0.05);
  EXPECT_EQ(b.undecided, 0);  // x = ±1 exactly has probability 0
  const SectionBasin again = section_basin(map, {Eigen::Vector2d::Zero()}, jacobian, s);
  EXPECT_EQ(again.converged, b.converged);
  s.half_width = 0.5;
  EXPECT_EQ(section_basin(map, {Eigen::Vector2d::Zero()}, jacobian, s).converged, 2000);
  s.half_width = 0.0;
  EXPECT_THROW(section_basin(map, {Eigen::Vector2d::Zero()}, jacobian, s), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::analysis
