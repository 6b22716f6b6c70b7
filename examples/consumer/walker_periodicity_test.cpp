// A user's test against the installed pdw: load a walker pdw ships, simulate it through the public
// API and assert that its gait is periodic and stable, as one would assert it of one's own walker.
#include <gtest/gtest.h>

#include <string>

#include <pdw/analysis/gait_analysis.hpp>
#include <pdw/analysis/gtest_periodicity.hpp>
#include <pdw/core/version.hpp>
#include <pdw/evolve/walker_stride_map.hpp>
#include <pdw/io/walker_file.hpp>
#include <pdw/sim/simulate.hpp>

namespace {

pdw::Walker shipped(const std::string& name) {
  return pdw::io::load_walker_file(std::string(PDW_WALKERS_DIR) + "/" + name).walker;
}

// What `pdw analyse WALKER.json` uses for the ODE walker, whose strides carry integration noise.
pdw::analysis::AnalysisSettings ode_walker_settings() {
  pdw::analysis::AnalysisSettings s;
  s.periodicity_tolerance = s.transient_tolerance = 1e-4;
  s.finite_difference_step = 1e-3;
  s.newton_tolerance = 1e-4;
  return s;
}

TEST(InstalledPdw, TheSlope005WalkerIsPeriodicAndStable) {
  const pdw::Walker walker = shipped("slope0.05-push.json");
  const pdw::SimSettings sim;  // dt 0.001, impacts located
  const pdw::analysis::GaitSeries series = pdw::evolve::walker_gait_series(walker, sim, 50);
  ASSERT_EQ(series.steps(), 50);
  const pdw::analysis::StrideMap map = pdw::evolve::walker_stride_map(walker, sim);
  const pdw::analysis::GaitAnalysis report = pdw::analysis::analyse_gait(series, &map, ode_walker_settings());
  EXPECT_TRUE(pdw::analysis::IsPeriodicAndStable(report));
  EXPECT_EQ(report.period, 1);
  EXPECT_LT(report.max_floquet_modulus, 1.0);
}

TEST(InstalledPdw, TheTable1WalkerFallsAndTheAssertionSaysWhy) {
  const pdw::Walker walker = shipped("counterexamples/paper-table1.json");
  pdw::SimSettings sim;
  sim.max_time = 20.0;
  EXPECT_EQ(pdw::simulate(walker, sim).outcome, pdw::Outcome::fell);
  const auto verdict = pdw::analysis::IsPeriodicAndStable(pdw::evolve::walker_gait_series(walker, pdw::SimSettings{}, 20),
                                                          nullptr, ode_walker_settings());
  EXPECT_FALSE(verdict);
  EXPECT_NE(std::string(verdict.message()).find("fell"), std::string::npos) << verdict.message();
}

TEST(InstalledPdw, HeadersAndPackageAgreeOnTheVersion) { EXPECT_STREQ(pdw::version, PDW_PACKAGE_VERSION); }

}  // namespace
