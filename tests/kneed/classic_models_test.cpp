// Classic models as special cases of the exact model: the compass gait of Goswami et al. with
// Drake's defaults, checked against the textbook equations written out independently here, and
// the simplest walker as the limit of a vanishing leg mass, checked against analysis/simplest_walker.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "analysis/fixed_point.hpp"
#include "analysis/simplest_walker.hpp"
#include "kneed/dynamics.hpp"
#include "kneed/impact.hpp"
#include "kneed/stride_map.hpp"

namespace pdw::kneed {
namespace {

// Compass gait: hip mass 10, leg masses 5 at a = b = 0.5 on legs of length 1, g 9.81, slope 0.0525.
// The leg is a thigh carrying the point mass at its lower end and a massless shank, welded.
Mechanism compass_gait() {
  Mechanism m;
  m.thigh = {0.5, 5.0, 0.5, 0.0, 0.0};
  m.shank = {0.5, 0.0, 0.0, 0.0, 0.0};
  m.hip_mass = 10.0;
  m.knees_locked = true;
  m.slope = 0.0525;
  m.gravity = 9.81;
  return m;
}

// The textbook compass gait (Goswami et al.; the form of Drake's examples/compass_gait): angles of
// the legs from the vertical, positive when the hip is ahead of the foot, so θ = γ − ours.
struct Textbook {
  double m = 5, mh = 10, l = 1, b = 0.5, a = 0.5, g = 9.81;
  Eigen::Vector2d acceleration(double st, double sw, double vst, double vsw) const {
    const double c = std::cos(sw - st), s = std::sin(st - sw);
    Eigen::Matrix2d M;
    M << mh * l * l + m * (l * l + a * a), -m * l * b * c, -m * l * b * c, m * b * b;
    const Eigen::Vector2d bias(-m * l * b * vsw * vsw * s - (mh * l + m * (a + l)) * g * std::sin(st),
                               m * l * b * vst * vst * s + m * b * g * std::sin(sw));
    return M.inverse() * -bias;
  }
  // Heel strike with the swing foot at the ground: (stance, swing) rates after, legs swapped.
  Eigen::Vector2d impact(double st, double sw, double vst, double vsw) const {
    const double cst = std::cos(st), csw = std::cos(sw), c = std::cos(sw - st), sst = std::sin(st), ssw = std::sin(sw);
    const double k = m * a + m * l + mh * l;
    Eigen::Matrix4d M;
    M << 2 * m + mh, 0, k * cst, -m * b * csw, 0, 2 * m + mh, -k * sst, m * b * ssw, k * cst, -k * sst,
        m * a * a + (m + mh) * l * l, -m * l * b * c, -m * b * csw, m * b * ssw, -m * l * b * c, m * b * b;
    Eigen::Matrix<double, 2, 4> J;
    J << 1, 0, l * cst, -l * csw, 0, 1, -l * sst, l * ssw;
    const Eigen::Vector4d v(0, 0, vst, vsw);
    const Eigen::Matrix4d Mi = M.inverse();
    const Eigen::Vector4d after = v - Mi * J.transpose() * (J * Mi * J.transpose()).inverse() * J * v;
    return {after(3), after(2)};
  }
};

TEST(CompassGait, EquationsOfMotionAreTheTextbooks) {
  const Model model(compass_gait());
  const Textbook tb;
  const double gamma = model.mechanism.slope;
  for (const auto& [st, sw, vst, vsw] : {std::array<double, 4>{0.27, -0.27, -1.1, -0.4},
                                         std::array<double, 4>{-0.1, 0.3, -0.7, 1.3},
                                         std::array<double, 4>{0.05, 0.0, 0.2, -2.0}}) {
    const SupportState<double> x{{st, 0.0, sw, 0.0}, {vst, 0.0, vsw, 0.0}};
    const Support<double> s = support_dynamics(model, x, {true, true});
    ASSERT_TRUE(s.ok);
    const Eigen::Vector2d a = tb.acceleration(gamma - st, gamma - sw, -vst, -vsw);
    EXPECT_NEAR(s.acceleration[theta_a], -a(0), 1e-12);
    EXPECT_NEAR(s.acceleration[theta_b], -a(1), 1e-12);
  }
}

TEST(CompassGait, HeelStrikeIsTheTextbooksAndTheTrailingFootLeaves) {
  const Model model(compass_gait());
  const Textbook tb;
  const double gamma = model.mechanism.slope, alpha = 0.25;
  // Feet on the ground at ±α about the slope normal, the swing leg ahead, legs moving as in a step.
  const std::array<double, 4> q{-alpha, 0.0, alpha, 0.0};
  const double vst = -1.2, vsw = 0.5;
  const Floating<double> f = floating_dynamics(model, 0.0, std::cos(alpha), q);
  EXPECT_NEAR(f.foot_height[0], 0.0, 1e-15);
  EXPECT_NEAR(f.foot_height[1], 0.0, 1e-15);
  const Vec2 hip = support_point_velocity(model, {q, {vst, 0.0, vsw, 0.0}}, Point::hip);  // about the stance foot
  const std::array<double, 6> v{hip.y, hip.z, vst, 0.0, vsw, 0.0};
  ImpactCandidates c;
  c.foot = {true, true};
  c.knee = {KneeMode::held, KneeMode::held};
  const ImpactChoice choice = choose_active_set(f, v, c);
  ASSERT_TRUE(choice.ok) << choice.failure;
  EXPECT_EQ(choice.consistent_sets, 1);
  EXPECT_TRUE(choice.set.foot[1]);   // the landing foot sticks
  EXPECT_FALSE(choice.set.foot[0]);  // the trailing foot leaves: found, not assumed
  const ImpactSolution<double> s = solve_impact(f, v, choice.set);
  const Eigen::Vector2d after = tb.impact(gamma + alpha, gamma - alpha, -vst, -vsw);  // new (stance, swing)
  EXPECT_NEAR(s.velocity[theta_b + 2], -after(0), 1e-12);
  EXPECT_NEAR(s.velocity[theta_a + 2], -after(1), 1e-12);
}

TEST(CompassGait, ItsStableGait) {
  Settings s;
  s.ignore_mid_stance_scuff = true;  // legs of equal length pass through the ground at mid-stance
  const Mechanism m = compass_gait();
  const auto map = kneed_stride_map(m, s), exact = kneed_stride_jacobian(m, s);
  Eigen::VectorXd x(6);
  x << 0.27, -0.27, 0.0, -1.2, -0.4, 0.0;
  for (int i = 0; i < 40; ++i) {
    const auto o = map(x);
    ASSERT_TRUE(o.ok) << o.failure;
    x = o.next;
  }
  analysis::AnalysisSettings as;
  as.newton_tolerance = 1e-13;
  const auto fp = analysis::find_fixed_point(map, x, 1, as, &exact);
  ASSERT_TRUE(fp.converged) << fp.failure;
  // Symmetric about the slope normal, as the heel strike demands, and walking down the slope.
  EXPECT_NEAR(fp.fixed_point(0), -fp.fixed_point(1), 1e-12);
  EXPECT_GT(fp.fixed_point(0), 0.0);
  EXPECT_NEAR(fp.cycle_length, 2.0 * std::sin(fp.fixed_point(0)), 1e-12);  // point feet: 2 l sin α
  // Energy lost per step = weight × drop along the slope's gravity: M g L sin γ per step.
  EXPECT_NEAR(fp.cycle_energy_lost, 20.0 * 9.81 * fp.cycle_length * std::sin(0.0525), 1e-9);
}

// The simplest walker: hip mass 1, a point mass μ at each foot, legs of length 1, g = 1.
Mechanism simplest(double mu, double slope) {
  Mechanism m;
  m.thigh = {0.5, 0.0, 0.0, 0.0, 0.0};
  m.shank = {0.5, mu, 0.5, 0.0, 0.0};
  m.hip_mass = 1.0;
  m.knees_locked = true;
  m.slope = slope;
  m.gravity = 1.0;
  return m;
}

// (θ, θ', φ, φ') of analysis/simplest_walker as our section: swing thigh = θ − φ.
Eigen::VectorXd as_section(const Eigen::VectorXd& g) {
  Eigen::VectorXd x(6);
  x << g(0), g(0) - g(2), 0.0, g(1), g(1) - g(3), 0.0;
  return x;
}

TEST(SimplestWalkerLimit, FixedPointApproachesGarciasAsTheLegMassVanishes) {
  const double slope = 0.009;
  const Eigen::VectorXd reference = as_section(analysis::simplest_walker_period_one_gait(slope, analysis::SimplestGait::long_period));
  Settings s;
  s.ignore_mid_stance_scuff = true;
  std::vector<double> errors;
  for (double mu : {1e-2, 1e-3, 1e-4}) {
    const Mechanism m = simplest(mu, slope);
    const auto map = kneed_stride_map(m, s), exact = kneed_stride_jacobian(m, s);
    analysis::AnalysisSettings as;
    as.newton_tolerance = 1e-13;
    const auto fp = analysis::find_fixed_point(map, reference, 1, as, &exact);
    ASSERT_TRUE(fp.converged) << "mu " << mu << ": " << fp.failure;
    errors.push_back((fp.fixed_point - reference).lpNorm<Eigen::Infinity>());
  }
  // First order in μ: ten times less mass, about ten times closer.
  EXPECT_LT(errors[1], errors[0] / 5);
  EXPECT_LT(errors[2], errors[1] / 5);
  EXPECT_LT(errors[2], 1e-4);
}

// A stride's failure prints its numbers with significant digits: a time limit of 1e-7 once read
// "no heel strike within 0.000000 time units".
TEST(CompassGait, AFailuresTinyNumbersKeepTheirDigits) {
  Settings s;
  s.ignore_mid_stance_scuff = true;
  s.max_stride_time = 1e-7;
  Eigen::VectorXd x(6);
  x << 0.27, -0.27, 0.0, -1.2, -0.4, 0.0;
  const auto o = kneed_stride_map(compass_gait(), s)(x);
  ASSERT_FALSE(o.ok);
  EXPECT_NE(o.failure.find("no heel strike within 1e-07 time units"), std::string::npos) << o.failure;
}

}  // namespace
}  // namespace pdw::kneed
