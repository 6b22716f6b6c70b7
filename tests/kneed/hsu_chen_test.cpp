// Hsu Chen's 5-mass kneed walker (assets/walkers/hsu-chen-kneed.json): the exact model with the
// bilateral stance latch against the same walker written out independently
// (hsu_chen_reference.hpp: Lagrangian of point masses, impacts by angular momentum), and what the
// latch does that the unilateral stops cannot (hold the trailing knee through a pulling impulse).
#include <gtest/gtest.h>

// Boost.Odeint's Fehlberg stepper copies scratch buffers before they are written (harmless).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "analysis/fixed_point.hpp"
#include "analysis/gait_analysis.hpp"
#include "analysis/verdict.hpp"
#include "hsu_chen_reference.hpp"
#include "io/mechanism_file.hpp"
#include "kneed/stride_map.hpp"
#include "kneed/walk.hpp"

namespace pdw::kneed {
namespace {

io::KneedWalkerFile hsu_chen_file() {
  return io::load_kneed_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/hsu-chen-kneed.json");
}

Eigen::VectorXd start_section() { return section_of(hsu_chen_file().start.state); }

std::array<double, 6> as_array(const Eigen::VectorXd& x) { return {x(0), x(1), x(2), x(3), x(4), x(5)}; }

double max_difference(const Eigen::VectorXd& a, const std::array<double, 6>& b) {
  double d = 0;
  for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(a(i) - b[i]));
  return d;
}

TEST(HsuChen, FileIsTheFiveMassWalkerWithTheBilateralLatch) {
  const Mechanism m = hsu_chen_file().mechanism;
  const hsu_chen::Parameters p;
  EXPECT_TRUE(m.stance_knee_latch);
  EXPECT_TRUE(m.latch_holds_heel_strike);
  EXPECT_DOUBLE_EQ(m.slope, p.slope);
  EXPECT_DOUBLE_EQ(m.gravity, p.g);
  EXPECT_DOUBLE_EQ(m.total_mass(), p.hip_mass + 2 * (p.thigh_mass + p.shank_mass));
  EXPECT_DOUBLE_EQ(m.thigh.com_along, p.thigh_mass_below_hip);
  EXPECT_DOUBLE_EQ(m.shank.com_along, p.shank_mass_below_knee);
}

// The first stride from the file's start: the exact model and the reference agree to the
// integrators' tolerances in the step period and in the section after the heel strike.
TEST(HsuChen, FirstStrideMatchesTheIndependentEquations) {
  const io::KneedWalkerFile file = hsu_chen_file();
  const analysis::StrideOutcome pdw = kneed_stride_map(file.mechanism)(start_section());
  ASSERT_TRUE(pdw.ok) << pdw.failure;
  const hsu_chen::Stride ref = hsu_chen::stride({}, as_array(start_section()));
  // Measured: 2.6e-14 in the period, 2.1e-13 in the section (tolerances 1e-12 and 1e-13).
  EXPECT_NEAR(pdw.period, ref.period, 3e-13);
  EXPECT_LT(max_difference(pdw.next, ref.next), 3e-12);
  EXPECT_EQ(pdw.next(2), 0.0);  // the new swing knee leaves its latch straight ...
  EXPECT_EQ(pdw.next(5), 0.0);  // ... and at rest
}

// The heel strike's rigid impact needs the trailing knee's latch to pull (the reference's latch
// impulse is negative): the bilateral latch holds it, so its rate is still 0 after the impulse;
// the unilateral stop (stance_latch) cannot pull, lets go, and the knee leaves bending.
TEST(HsuChen, LatchHoldsThePullingHeelStrikeImpulse) {
  const hsu_chen::Stride ref = hsu_chen::stride({}, as_array(start_section()));
  EXPECT_LT(ref.latch_impulse, -1e-4);  // measured -0.00304 (the issue's -0.003)
  Mechanism latch = hsu_chen_file().mechanism;
  Mechanism stops = latch;
  stops.latch_holds_heel_strike = false;
  Eigen::VectorXd full = full_state_of(state_from_section(latch, start_section()));
  const analysis::StrideOutcome held = kneed_full_stride_map(latch)(full);
  const analysis::StrideOutcome released = kneed_full_stride_map(stops)(full);
  ASSERT_TRUE(held.ok) << held.failure;
  ASSERT_TRUE(released.ok) << released.failure;
  EXPECT_EQ(held.next(3), 0.0);  // swing knee (the old stance knee) flexion and rate
  EXPECT_EQ(held.next(7), 0.0);
  EXPECT_GT(released.next(7), 1.0);  // released by the impulse, bending at 4.13 rad/s
  EXPECT_NEAR(held.period, released.period, 1e-15);  // the same stride up to the heel strike
}

// The reference's stride on its 3 free coordinates (after a heel strike θ_swing = −θ_stance and
// the knee is straight and at rest): z = (θ_stance, θ̇_stance, θ̇_swing).
Eigen::Vector3d reduced_stride(const hsu_chen::Parameters& p, const Eigen::Vector3d& z) {
  const hsu_chen::Stride s = hsu_chen::stride(p, {z(0), -z(0), 0, z(1), z(2), 0});
  return {s.next[0], s.next[3], s.next[4]};
}

Eigen::Matrix3d reference_jacobian(const hsu_chen::Parameters& p, const Eigen::Vector3d& z) {
  Eigen::Matrix3d J;
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j)
    J.col(j) = (reduced_stride(p, z + h * Eigen::Vector3d::Unit(j)) - reduced_stride(p, z - h * Eigen::Vector3d::Unit(j))) / (2 * h);
  return J;
}

// The reference's own Newton with central differences.
Eigen::Vector3d reference_fixed_point(const hsu_chen::Parameters& p, Eigen::Vector3d z) {
  for (int it = 0; it < 8; ++it)
    z -= (reference_jacobian(p, z) - Eigen::Matrix3d::Identity()).lu().solve(reduced_stride(p, z) - z);
  EXPECT_LT((reduced_stride(p, z) - z).cwiseAbs().maxCoeff(), 1e-12);
  return z;
}

// Fixed point and multipliers: the reference's by its own Newton, the exact model's by pdw's
// Newton with its exact Jacobian.
TEST(HsuChen, FixedPointAndMultipliersMatchTheIndependentEquations) {
  const hsu_chen::Parameters p;
  const Eigen::VectorXd x0 = start_section();
  const Eigen::Vector3d z = reference_fixed_point(p, {x0(0), x0(3), x0(4)});
  const Eigen::Matrix3d J = reference_jacobian(p, z);

  const Mechanism m = hsu_chen_file().mechanism;
  const analysis::StrideMap map = kneed_stride_map(m), exact = kneed_stride_jacobian(m);
  const analysis::FixedPointResult f = analysis::find_fixed_point(map, x0, 1, {}, &exact);
  ASSERT_TRUE(f.converged) << f.failure;
  // Measured: 3e-14 in the angles, 9e-13 in the rates, 7.9e-14 in the step period.
  EXPECT_NEAR(f.fixed_point(0), z(0), 1e-11);
  EXPECT_NEAR(f.fixed_point(1), -z(0), 1e-11);
  EXPECT_NEAR(f.fixed_point(3), z(1), 1e-11);
  EXPECT_NEAR(f.fixed_point(4), z(2), 1e-11);
  EXPECT_NEAR(f.cycle_time, hsu_chen::stride(p, {z(0), -z(0), 0, z(1), z(2), 0}).period, 1e-12);

  // The three free multipliers; the exact model's other three are the pinned zeros.
  auto sorted = [](const Eigen::VectorXcd& v) {
    std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
    std::sort(s.begin(), s.end(), [](auto a, auto b) { return std::abs(a) != std::abs(b) ? std::abs(a) > std::abs(b) : a.imag() > b.imag(); });
    return s;
  };
  const auto ref = sorted(Eigen::EigenSolver<Eigen::Matrix3d>(J).eigenvalues());
  const auto ours = sorted(Eigen::EigenSolver<Eigen::MatrixXd>(f.jacobian).eigenvalues());
  // 0.548 ± 0.499i and 0.108; measured 5e-10 and 1.1e-9 apart (the differences' truncation).
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(ours[i] - ref[i]), 1e-8) << i;
  for (int i = 3; i < 6; ++i) EXPECT_LT(std::abs(ours[i]), 1e-9) << i;
  EXPECT_LT(std::abs(ours[0]), 1.0);
}

// Where `pdw sweep --model kneed --slopes 0.03:0.13:0.001` puts the period-1 gait's fold (where it
// begins) and flip (where it loses stability), the reference's multipliers are +1 and −1: at the
// fold at pdw's orbit (a fixed point of the reference too), at the flip at the reference's own.
TEST(HsuChen, TheSweepsFoldAndFlipAreTheReferences) {
  hsu_chen::Parameters fold;
  fold.slope = 0.04321782782205459;
  const Eigen::Vector3d at_fold(0.2261843584886217, -1.143052205053772, -0.3495262673029963);
  EXPECT_LT((reduced_stride(fold, at_fold) - at_fold).cwiseAbs().maxCoeff(), 1e-11);  // measured 1.3e-13
  const Eigen::Vector3cd fold_multipliers = Eigen::EigenSolver<Eigen::Matrix3d>(reference_jacobian(fold, at_fold)).eigenvalues();
  double to_one = 1.0;
  for (int i = 0; i < 3; ++i) to_one = std::min(to_one, std::abs(fold_multipliers(i) - 1.0));
  EXPECT_LT(to_one, 1e-7);  // measured 1.0e-8

  hsu_chen::Parameters flip;
  flip.slope = 0.1100471398723947;
  const Eigen::Vector3d at_flip = reference_fixed_point(flip, {0.3157, -1.1761, 1.0359});
  const Eigen::Vector3cd flip_multipliers = Eigen::EigenSolver<Eigen::Matrix3d>(reference_jacobian(flip, at_flip)).eigenvalues();
  double to_minus_one = 1.0;
  for (int i = 0; i < 3; ++i) to_minus_one = std::min(to_minus_one, std::abs(flip_multipliers(i) + 1.0));
  EXPECT_LT(to_minus_one, 1e-8);  // measured 1.6e-9
}

// With the bilateral latch the walker walks on its gait: 60 steps, period 1, stable.  With the
// unilateral stops it cannot: the released trailing knee brings it down within 10 steps.
TEST(HsuChen, WalksPeriodicAndStableOnlyWithTheBilateralLatch) {
  const io::KneedWalkerFile file = hsu_chen_file();
  const Model model(file.mechanism);
  const analysis::GaitSeries walk = walk_gait_series(model, {}, file.start, 60);
  ASSERT_EQ(walk.steps(), 60) << walk.failure;
  const analysis::StrideMap map = kneed_stride_map(file.mechanism), exact = kneed_stride_jacobian(file.mechanism);
  const analysis::PeriodicityVerdict v = analysis::judge(analysis::analyse_gait(walk, &map, {}, &exact));
  EXPECT_TRUE(v.periodic_and_stable()) << v.explanation();
  EXPECT_EQ(v.period, 1);

  Mechanism stops = file.mechanism;
  stops.latch_holds_heel_strike = false;
  const analysis::GaitSeries fails = walk_gait_series(Model(stops), {}, file.start, 60);
  EXPECT_LT(fails.steps(), 10);
  EXPECT_FALSE(fails.failure.empty());
}

}  // namespace
}  // namespace pdw::kneed
