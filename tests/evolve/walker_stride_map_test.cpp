// The analyser on the ODE walker: a shipped walker's gait is periodic and stable, its stride map
// restarted from the walk's own sections is the walk's next step, and the map is smooth enough that
// its multipliers do not depend on the time step or the difference step.
#include "evolve/walker_stride_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/gait_analysis.hpp"
#include "analysis/roughness.hpp"
#include "analysis/gtest_periodicity.hpp"
#include "analysis/verdict.hpp"
#include "io/gait_files.hpp"
#include "io/walker_file.hpp"
#include "shared/shipped_walker.hpp"

namespace pdw::evolve {
namespace {

analysis::AnalysisSettings ode_settings() {
  analysis::AnalysisSettings s;  // the defaults `pdw analyse WALKER.json` uses
  s.periodicity_tolerance = s.transient_tolerance = 1e-6;
  s.finite_difference_step = 1e-5;
  s.newton_tolerance = 1e-9;
  return s;
}

TEST(WalkerStrideMap, AStrideRestartedFromAWalksSectionIsTheWalksNextStep) {
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json");
  const analysis::GaitSeries series = walker_gait_series(w, SimSettings{}, 30);
  ASSERT_EQ(series.steps(), 30);
  const auto map = walker_stride_map(w, SimSettings{});
  for (int n : {3, 25}) {
    const analysis::StrideOutcome next = map(series.sections[n]);
    ASSERT_TRUE(next.ok) << next.failure;
    // The walk re-places its bodies from these coordinates after each heel strike, so the restart
    // is the walk's own step up to rounding; before that it missed by 2e-7 (joint drift), and
    // before impacts had their own steps by up to 1e-4.
    EXPECT_LT((next.next - series.sections[n + 1]).lpNorm<Eigen::Infinity>(), 1e-10) << "step " << n;
    EXPECT_NEAR(next.period, series.step_periods[n], 1e-9) << "step " << n;
  }
}

TEST(WalkerStrideMap, AHeelStrikeThatReleasesTheStanceKneeNeedsTheFullState) {
  // This walker's early heel strikes leave the stance knee opening: the section (stance knee
  // restarted straight and still) is then not the walk's state; the full state is.
  const Walker w = pdw_test::load_shipped_walker("evolved-rest-pushfamily-slope0.1.json");
  const analysis::GaitSeries full = walker_gait_series(w, SimSettings{}, 16, WalkerCoordinates::full_state);
  ASSERT_EQ(full.steps(), 16);
  ASSERT_TRUE(heel_strikes_release_stance_knee(full, 4));
  int n = 4;  // the heel strike that released the stance knee fastest
  for (int m = 4; m < full.steps(); ++m)
    if (full.sections[m](5) > full.sections[n](5)) n = m;
  ASSERT_GT(full.sections[n](5), 1e-2);
  const auto full_map = walker_stride_map(w, SimSettings{}, WalkerCoordinates::full_state);
  const analysis::StrideOutcome exact = full_map(full.sections[n]);
  ASSERT_TRUE(exact.ok) << exact.failure;
  EXPECT_LT((exact.next - full.sections[n + 1]).lpNorm<Eigen::Infinity>(), 1e-10);
  const analysis::GaitSeries section = section_series(full);
  const analysis::StrideOutcome reset = walker_stride_map(w, SimSettings{})(section.sections[n]);
  ASSERT_TRUE(reset.ok) << reset.failure;
  EXPECT_GT((reset.next - section.sections[n + 1]).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_FALSE(heel_strikes_release_stance_knee(walker_gait_series(pdw_test::load_shipped_walker("slope0.05-push.json"), SimSettings{}, 12,
                                                                   WalkerCoordinates::full_state), 4));
}

TEST(WalkerStrideMap, TheStrideMapIsSmoothOverTheStepsFiniteDifferencesUse) {
  // Before impacts had their own steps and contacts persisted, the quotient at h = 1e-7 read 3473
  // in the first direction (a 3.5e-4 jump) against a slope of ~2, and the map blew up at 1e-2.
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json");
  const analysis::GaitSeries series = walker_gait_series(w, SimSettings{}, 20);
  const auto map = walker_stride_map(w, SimSettings{});
  const auto r = analysis::probe_roughness(map, series.sections.back(), 1, {1e-7, 1e-6, 1e-5, 1e-4, 1e-3});
  ASSERT_TRUE(r.ok()) << r.failure;
  for (std::size_t i = 0; i < r.plateaus.size(); ++i) {
    EXPECT_EQ(r.plateaus[i].first, 0) << "direction " << i;
    EXPECT_EQ(r.plateaus[i].last, 4) << "direction " << i;
  }
}

TEST(WalkerStrideMap, MultipliersAgreeAcrossTimeStepsAndDifferenceSteps) {
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json");
  std::vector<double> moduli;
  for (double dt : {0.001, 0.0005}) {
    SimSettings sim;
    sim.dt = dt;
    const auto map = walker_stride_map(w, sim);
    const auto fixed = analysis::find_fixed_point(map, walker_gait_series(w, sim, 20).sections.back(), 1, ode_settings());
    ASSERT_TRUE(fixed.converged) << "dt " << dt << ": " << fixed.failure;
    moduli.push_back(analysis::floquet_multipliers(fixed.jacobian, ode_settings()).max_modulus);
    if (dt < 0.001) continue;
    analysis::AnalysisSettings s = ode_settings();
    s.finite_difference_step = 1e-6;  // a decade below the default
    const auto j = analysis::finite_difference_jacobian(map, fixed.fixed_point, 1, s);
    ASSERT_TRUE(j.ok) << j.failure;
    moduli.push_back(analysis::floquet_multipliers(j.jacobian, s).max_modulus);
  }
  const auto [lo, hi] = std::minmax_element(moduli.begin(), moduli.end());
  // Measured: 0.3934-0.3939 (before: 0.371 at dt 0.001, 0.475 at 0.0005, 14.4 at h = 0.003).
  EXPECT_LT(*hi - *lo, 0.01) << "max |lambda| from " << *lo << " to " << *hi;
  EXPECT_LT(*hi, 0.5);
}

TEST(WalkerStrideMap, ShippedWalkerIsPeriodicAndStable) {
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json");
  const analysis::GaitSeries series = walker_gait_series(w, SimSettings{}, 50);
  const auto map = walker_stride_map(w, SimSettings{});
  const analysis::GaitAnalysis report = analysis::analyse_gait(series, &map, ode_settings());
  EXPECT_TRUE(analysis::IsPeriodicAndStable(report));
  EXPECT_EQ(report.period, 1);
  ASSERT_TRUE(report.fixed_point.has_value());
  EXPECT_TRUE(report.fixed_point->converged) << report.fixed_point->failure;
  EXPECT_TRUE(report.multipliers.has_value());
  EXPECT_LT(report.max_floquet_modulus, 0.9);
}

TEST(WalkerStrideMap, TheTable1WalkerFallsAndIsNotPeriodic) {
  const analysis::GaitSeries series = walker_gait_series(Walker{}, SimSettings{}, 20);
  EXPECT_TRUE(series.fell);
  EXPECT_FALSE(analysis::IsPeriodicAndStable(series, nullptr, ode_settings()));
}

// A walker that stands still on a level floor stalls; `pdw analyse` used to say it fell.
TEST(WalkerStrideMap, AWalkerThatStandsStillStallsAndIsNotSaidToFall) {
  Walker w = pdw_test::load_shipped_walker("slope0.1-rest.json");
  w.slope = 0.0;
  const analysis::GaitSeries series = walker_gait_series(w, SimSettings{}, 5);
  ASSERT_TRUE(series.fell);
  EXPECT_EQ(series.ended, "stalled") << series.failure;
  const analysis::GaitAnalysis report = analysis::analyse_gait(series, nullptr, ode_settings());
  const std::string why = analysis::judge(report).explanation();
  EXPECT_EQ(why.rfind("stalled during step 1 (after 0 complete steps): no heel strike for 15 time units", 0), 0u) << why;
  EXPECT_EQ(io::gait_json(report, nullptr).at("outcome"), "stalled");
  // A fall is still a fall.
  const analysis::GaitSeries table1 = walker_gait_series(Walker{}, SimSettings{}, 20);
  EXPECT_EQ(table1.ended, "fell");
  EXPECT_EQ(io::gait_json(analysis::analyse_gait(table1, nullptr, ode_settings()), nullptr).at("outcome"), "fell");
}

}  // namespace
}  // namespace pdw::evolve
