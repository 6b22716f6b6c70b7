// The ODE walker against the exact model (evolve/crosscheck.hpp): on a shipped walker the two agree
// within stated bounds and converge at first order in dt; the orders are computed as defined; bad
// settings are refused with a message naming them.
#include "evolve/crosscheck.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "evolve/kneed_walk.hpp"
#include "evolve/walker_stride_map.hpp"
#include "io/walker_file.hpp"
#include "kneed/from_genes.hpp"
#include "sim/dt_range.hpp"
#include "shared/shipped_walker.hpp"

namespace pdw::evolve {
namespace {

TEST(Crosscheck, OrderOfConvergenceIsTheSlopeOfTheDifferencesInDt) {
  EXPECT_NEAR(convergence_order(0.001, 3e-4, 0.0005, 1.5e-4), 1.0, 1e-12);
  EXPECT_NEAR(convergence_order(0.001, 4e-6, 0.0005, 1e-6), 2.0, 1e-12);
  EXPECT_NEAR(convergence_order(0.002, 1e-3, 0.001, 1e-3), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(convergence_order(0.001, 0.0, 0.0005, 1e-6)));
  EXPECT_TRUE(std::isnan(convergence_order(0.001, crosscheck_nan, 0.0005, 1e-6)));
}

TEST(Crosscheck, RelativeDifferencesAreOverTheExactFigures) {
  Landing exact{true, "", 4.0, Eigen::VectorXd::Constant(6, 0.5)};
  Landing ode = exact;
  ode.period = 4.002;
  ode.section(3) = -0.5;  // a sign flip in one coordinate: |x - x_e|_inf = 1, over |x_e|_inf = 0.5
  const Difference d = relative_difference(ode, exact);
  EXPECT_NEAR(d.period, 5e-4, 1e-15);
  EXPECT_NEAR(d.section, 2.0, 1e-15);
  ode.ok = false;
  EXPECT_TRUE(std::isnan(relative_difference(ode, exact).period));
}

void expect_refused(CrosscheckSettings s, const std::string& words) {
  try {
    validate(s);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Crosscheck, BadSettingsAreRefusedNamingThem) {
  CrosscheckSettings s = default_crosscheck_settings();
  s.dts = {};
  expect_refused(s, "no time step");
  s.dts = {0.001, -0.25};
  expect_refused(s, "time step -0.25: expected a number in [1e-06, 0.1] (time units), the range of sim.dt");
  s.dts = {0.001, std::nan("")};
  expect_refused(s, "time step nan: expected a number in [1e-06, 0.1] (time units), the range of sim.dt");
  // sim.dt's range, as pdw simulate --dt has it (issue 26, probe 7): 1e-9 ran past 30 s, 0.5
  // was accepted and pulled a joint apart.
  s.dts = {0.5, 0.001};
  expect_refused(s, "time step 0.5: expected a number in [1e-06, 0.1] (time units), the range of sim.dt");
  s.dts = {0.001, 1e-9};
  expect_refused(s, "time step 1e-09: expected a number in [1e-06, 0.1] (time units), the range of sim.dt");
  s.dts = {max_dt, min_dt};
  EXPECT_NO_THROW(validate(s));
  s.dts = {0.001, 0.001};
  expect_refused(s, "time step 0.001 is given twice");
  s = default_crosscheck_settings();
  s.sim.coulomb_friction = -1;
  expect_refused(s, "coulomb_friction = -1");
  EXPECT_THROW(crosscheck_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s), std::invalid_argument);
}

// Measured (docs/crosscheck.md): at dt 0.001 one stride differs by 2.0e-4 in period and 8.6e-4 in
// state, the orbit by 2.1e-3 in state, max |lambda| 0.4224 in both; halving dt halves them.  The
// bounds leave 1.5-2x room; a first-order method reads an order near 1.
TEST(Crosscheck, AShippedWalkerAgreesWithTheExactModelAtFirstOrderInDt) {
  CrosscheckSettings s = default_crosscheck_settings();
  s.dts = {0.001, 0.0005};
  s.sim.coulomb_friction = 1000;  // docs/model.md, "Why Coulomb friction"
  const WalkerCrosscheck r = crosscheck_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s);
  ASSERT_TRUE(r.exact_cycle.found) << r.exact_cycle.failure;
  EXPECT_EQ(r.exact_cycle.period, 1);
  ASSERT_EQ(r.ode.size(), 2u);
  const OdeCrosscheck& coarse = r.ode[0];
  ASSERT_TRUE(coarse.cycle.found) << coarse.cycle.failure;
  EXPECT_LT(coarse.stride_difference.period, 4e-4);
  EXPECT_LT(coarse.stride_difference.section, 1.5e-3);
  EXPECT_LT(coarse.cycle_difference.period, 2e-4);
  EXPECT_LT(coarse.cycle_difference.section, 3e-3);
  EXPECT_LT(coarse.first_step_difference.period, 8e-4);
  EXPECT_NEAR(coarse.cycle.max_multiplier, r.exact_cycle.max_multiplier, 0.01);
  EXPECT_NEAR(r.orders.stride_section[0], 1.0, 0.2);
  EXPECT_NEAR(r.orders.cycle_section[0], 1.0, 0.2);
  EXPECT_NEAR(r.orders.first_step_period[0], 1.0, 0.2);
}

// With unbounded friction the ODE walker converges to another walker: the state differences stay
// at ~3e-2 as dt halves (order ~0.05, measured) and the multiplier is 0.394, not 0.422.
TEST(Crosscheck, WithUnboundedFrictionTheStatesDoNotConverge) {
  CrosscheckSettings s = default_crosscheck_settings();
  s.dts = {0.001, 0.0005};
  s.sim.coulomb_friction = 0;
  const WalkerCrosscheck r = crosscheck_walker(pdw_test::load_shipped_walker("slope0.05-push.json"), s);
  ASSERT_TRUE(r.ode[0].cycle.found) << r.ode[0].cycle.failure;
  EXPECT_GT(r.ode[1].cycle_difference.section, 1e-2);
  EXPECT_LT(r.orders.cycle_section[0], 0.3);
  EXPECT_GT(std::abs(r.ode[0].cycle.max_multiplier - r.exact_cycle.max_multiplier), 0.02);
}

// The heel strike lifts the trailing foot, so its contact carries no impulse.  ODE's solver bounds
// friction by the normal force of the frictionless problem, which on evolved-curriculum-slope0.21
// is positive: the lifted foot kept a tangential impulse and one stride from the exact fixed
// point ended 3.0e-2 away at every dt (measured).  Solved again without that contact
// (sim/walker_sim.cpp) the stride differs by 4.1e-4 at dt 0.001 and 2.0e-4 at 0.0005 (measured).
TEST(Crosscheck, TheTrailingFootThatAHeelStrikeLiftsCarriesNoFriction) {
  const Walker w = pdw_test::load_shipped_walker("evolved-curriculum-slope0.21.json");
  const KneedWalker k{kneed::mechanism_from_walker(w), {kneed::initial_state(w), false}, {}};
  const Eigen::VectorXd x = kneed_gait_series(k, 80).sections.back();  // the exact orbit (max |λ| 0.58)
  const analysis::StrideOutcome exact = kneed_section_map(k)(x);
  ASSERT_TRUE(exact.ok) << exact.failure;
  auto difference = [&](double dt, double mu) {
    SimSettings sim;
    sim.dt = dt;
    sim.coulomb_friction = mu;
    const analysis::StrideOutcome ode = walker_stride_map(w, sim)(x);
    EXPECT_TRUE(ode.ok) << ode.failure;
    return ode.ok ? (ode.next - exact.next).lpNorm<Eigen::Infinity>() / exact.next.lpNorm<Eigen::Infinity>() : 1.0;
  };
  const double coarse = difference(0.001, 1000), fine = difference(0.0005, 1000);
  EXPECT_LT(coarse, 8e-4);
  EXPECT_NEAR(convergence_order(0.001, coarse, 0.0005, fine), 1.0, 0.2);
  EXPECT_GT(difference(0.001, 0), 2e-2);  // unbounded friction holds the foot, as ODE does
}

}  // namespace
}  // namespace pdw::evolve
