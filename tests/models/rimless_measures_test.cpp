// The measures of docs/measures.md on the rimless wheel, against its closed forms: the step-down
// (energy over each stance and the impact ω+ = cos 2α ω−, step times by quadrature: no ODE, no
// event location), the basin (every ω above the one that just gets over the top converges), and
// the Markov chain's MFPT against Monte Carlo's.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>

#include "analysis/first_passage_chain.hpp"
#include "analysis/first_passage_monte_carlo.hpp"
#include "analysis/gait_sensitivity.hpp"
#include "analysis/section_basin.hpp"
#include "models/rimless/rimless_wheel.hpp"

namespace pdw::models::rimless {
namespace {

const RimlessWheel wheel{};  // 8 spokes, l 1, g 9.81, slope 0.08: the shipped wheel

double k() { return wheel.gravity / wheel.spoke_length; }
double alpha() { return wheel.half_angle(); }
double fixed_omega() { return std::sqrt(4.0 * k() * std::sin(alpha()) * std::sin(wheel.slope)) / std::tan(2.0 * alpha()); }

// The stance from `from` (with rate `omega`) to `to`: the rate at `to` by energy and the time by
// Gauss-Kronrod.
struct Stance {
  double omega, time;
};
Stance stance(double from, double omega, double to) {
  const double g = wheel.slope;
  const auto rate = [&](double theta) { return std::sqrt(omega * omega + 2.0 * k() * (std::cos(from + g) - std::cos(theta + g))); };
  const double time = boost::math::quadrature::gauss_kronrod<double, 61>::integrate([&](double t) { return 1.0 / rate(t); }, from, to, 15, 1e-15);
  return {rate(to), time};
}

// The GSN to a step-down of h by the closed forms, iterated until the deviation is 1e-10.
double closed_form_gsn(double h) {
  const double a = alpha(), c = std::cos(2 * a), x = fixed_omega(), l = wheel.spoke_length;
  const double t_nominal = stance(-a, x, a).time, length = 2 * l * std::sin(a);
  const double strike = a + std::asin(h * std::cos(wheel.slope) / (2 * l * std::sin(a)));
  const Stance down = stance(-a, x, strike);
  const Stance after = stance(strike - 2 * a, c * down.omega, a);
  double sum = std::pow((down.time - t_nominal) / h, 2) + std::pow((length * std::cos(strike - a) - length) / h, 2) +
               std::pow((after.time - t_nominal) / h, 2);
  for (double w = c * after.omega; std::abs(w - x) > 1e-10;) {
    const Stance s = stance(-a, w, a);
    sum += std::pow((s.time - t_nominal) / h, 2);
    w = c * s.omega;
  }
  return std::sqrt(sum);
}

TEST(RimlessMeasures, TheExactStepDownMatchesTheClosedForm) {
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, fixed_omega());
  for (const double h : {1e-4, 1e-3}) {
    const analysis::Disturbance down = [h](const Eigen::VectorXd& s) { return rimless_step_down(wheel, h, s); };
    const analysis::GaitSensitivity g = analysis::gait_sensitivity(rimless_stride_map(wheel), {x}, down, h);
    ASSERT_TRUE(g.ok) << g.failure;
    EXPECT_NEAR(g.norm, closed_form_gsn(h), 1e-6 * g.norm) << "h " << h;
    EXPECT_EQ(g.responses[0].step_length[1], 0.0);  // the step off the lower ground is a whole chord
  }
  EXPECT_THROW(step_down_strike_angle(wheel, 0.8), std::invalid_argument);  // deeper than a spoke reaches
}

// The slope step changes one step's slope only; the true step-down also starts the next step
// nearer upright.  To first order the first step's time response is the same, the rest is not.
TEST(RimlessMeasures, TheSlopeStepIsNotTheStepDown) {
  const double h = 1e-4;
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, fixed_omega());
  const double delta = analysis::step_down_slope_change(wheel.slope, 2 * std::sin(alpha()), h);
  const analysis::GaitSensitivity slope = analysis::gait_sensitivity(rimless_stride_map(wheel), {x},
                                                                     analysis::slope_step(rimless_family(wheel), wheel.slope, delta), h);
  const analysis::GaitSensitivity down = analysis::gait_sensitivity(
      rimless_stride_map(wheel), {x}, [h](const Eigen::VectorXd& s) { return rimless_step_down(wheel, h, s); }, h);
  EXPECT_GT(std::abs(down.norm - slope.norm), 0.1 * down.norm) << down.norm << " " << slope.norm;
}

TEST(RimlessMeasures, TheBasinIsEveryOmegaThatGetsOverTheTop) {
  const double omega_min = std::sqrt(2 * k() * (1 - std::cos(alpha() - wheel.slope))), x = fixed_omega(), w = 0.2;
  const double share = (x + w - omega_min) / (2 * w);
  analysis::SectionBasinSettings s;
  s.half_width = w;
  s.samples = 2000;
  const analysis::SectionBasin b =
      analysis::section_basin(rimless_stride_map(wheel), {Eigen::VectorXd::Constant(1, x)}, Eigen::MatrixXd::Constant(1, 1, 0.5), s);
  EXPECT_EQ(b.undecided, 0);
  EXPECT_LT(b.lower, share);
  EXPECT_GT(b.upper, share);
  EXPECT_LT(b.upper - b.lower, 0.04);
}

TEST(RimlessMeasures, TheMarkovChainAgreesWithMonteCarlo) {
  const analysis::RandomSlope slope{wheel.slope, 0.02};
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, fixed_omega());
  analysis::MonteCarloSettings ms;
  ms.walks = 1000;
  const analysis::FirstPassageMonteCarlo m = analysis::first_passage_monte_carlo(rimless_family(wheel), x, slope, ms);
  analysis::MarkovChainSettings cs;
  cs.slope_bins = 41;
  cs.cell_widths = (m.high - m.low) / 160;
  const analysis::FirstPassageChain c = analysis::first_passage_chain(rimless_family(wheel), x, slope, cs);
  ASSERT_GT(m.falls, 950);
  EXPECT_GT(c.mfpt_start, m.lower);
  EXPECT_LT(c.mfpt_start, m.upper);
  EXPECT_NEAR(c.mfpt_eigenvalue, c.mfpt_start, 0.05 * c.mfpt_start);  // falls are rare against the wheel's settling
}

}  // namespace
}  // namespace pdw::models::rimless
