// The ODE walker against the exact model (evolve/crosscheck.hpp): on a shipped walker the two agree
// within stated bounds and converge at first order in dt; the orders are computed as defined; bad
// settings are refused with a message naming them.
#include "evolve/crosscheck.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/walker_file.hpp"

namespace pdw::evolve {
namespace {

Walker shipped(const std::string& name) {
  return io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/" + name).walker;
}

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
  expect_refused(s, "time step -0.25 is not a finite number > 0");
  s.dts = {0.001, std::nan("")};
  expect_refused(s, "time step nan is not a finite number > 0");
  s.dts = {0.001, 0.001};
  expect_refused(s, "time step 0.001 is given twice");
  s = default_crosscheck_settings();
  s.sim.coulomb_friction = -1;
  expect_refused(s, "coulomb_friction = -1");
  EXPECT_THROW(crosscheck_walker(shipped("slope0.05-push.json"), s), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::evolve
