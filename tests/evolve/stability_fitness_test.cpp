// The stability score's ladder (stability_fitness.hpp): a period-1 walker that walks onto its orbit
// in both models gets the orbit's multiplier and a stable margin up the slope, and the score the
// formula gives; a walker that falls in ODE from its start scores its ODE steps only, even where
// the exact model has a stable orbit near where it got to; a walker whose ODE walk settles on
// another gait than the exact model's, or a walk that has not yet settled on the orbit, earns no
// orbit; the walker problem in stability mode scores genomes so, with the ODE walk as its metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/stability_fitness.hpp"
#include "evolve/walk_period.hpp"
#include "evolve/walker_problem.hpp"
#include "io/walker_file.hpp"
#include "kneed/from_genes.hpp"
#include "shared/shipped_walker.hpp"

namespace pdw::evolve {
namespace {

// The GA evaluations' step, with the feet's friction as the score's test needs it.
SimSettings evaluation_sim(double coulomb_friction) {
  SimSettings sim;
  sim.dt = 0.005;
  sim.coulomb_friction = coulomb_friction;
  return sim;
}

TEST(StabilityFitness, APeriodOneWalkerScoresItsOrbitAndItsStableMargin) {
  const StabilitySettings settings;
  const StabilityScore s = stability_score(pdw_test::load_shipped_walker("slope0.05-push.json", true), evaluation_sim(1000), settings);
  EXPECT_EQ(s.ode_steps, settings.ode_steps) << s.failure;
  EXPECT_EQ(s.ode_outcome, Outcome::walking);
  EXPECT_EQ(s.steps, settings.walk_steps) << s.failure;
  EXPECT_EQ(s.period, 1) << s.failure;
  EXPECT_LT(s.orbit_distance, settings.orbit_tolerance);
  EXPECT_NEAR(s.exact_max_multiplier, 0.4224, 1e-3);  // as pdw analyse --model kneed gives it
  EXPECT_NEAR(s.ode_max_multiplier, 0.4224, 0.02);    // the ODE walker's at dt 0.005, Coulomb friction
  EXPECT_EQ(s.max_multiplier, std::max(s.ode_max_multiplier, s.exact_max_multiplier));
  EXPECT_GE(s.stable_margin, 0.0);
  EXPECT_LE(s.stable_margin, settings.margin_step * settings.margin_steps + 1e-12);
  EXPECT_DOUBLE_EQ(s.fitness, 1.0 + 1.0 + 1.0 + 2.0 * (1.0 - s.max_multiplier) +
                                  s.stable_margin / (settings.margin_step * settings.margin_steps));
  EXPECT_GT(s.ode_distance, 0.0);
  EXPECT_TRUE(s.failure.empty()) << s.failure;
}

// A period-2 gait has an unstable period-1 orbit beside it (born where it flipped); the score is
// the gait's own: the from-rest walker of slope 0.1 walks period 2 in both models (max |λ| 0.216
// ODE, 0.215 exact at dt 0.001, Coulomb friction).
TEST(StabilityFitness, APeriodTwoWalkerScoresItsPeriodTwoOrbit) {
  StabilitySettings settings;
  settings.margin_steps = 0;  // the orbit is the point here
  const StabilityScore s = stability_score(pdw_test::load_shipped_walker("evolved-rest-pushfamily-slope0.1.json", true), evaluation_sim(1000), settings);
  EXPECT_EQ(s.period, 2) << s.failure;
  EXPECT_NEAR(s.exact_max_multiplier, 0.215, 2e-3);
  EXPECT_NEAR(s.ode_max_multiplier, 0.215, 0.05);  // at dt 0.005
  EXPECT_DOUBLE_EQ(s.fitness, 3.0 + 2.0 * (1.0 - s.max_multiplier));
}

// The from-rest walker of slope 0.15 put on slope 0.21 falls at once in both models, yet from its
// start Newton finds a period-1 orbit of the exact model (unstable, max |λ| 3.4).  A walker that
// falls from its start has no gait to score, stable or not: it scores its ODE steps.
TEST(StabilityFitness, AWalkerThatFallsInOdeFromItsStartScoresItsStepsOnly) {
  Walker w = pdw_test::load_shipped_walker("counterexamples/evolved-rest-slope0.15.json", true);
  w.slope = 0.21;
  const StabilitySettings settings;
  const StabilityScore s = stability_score(w, evaluation_sim(1000), settings);
  EXPECT_LT(s.ode_steps, 2);
  EXPECT_EQ(s.ode_outcome, Outcome::fell);
  EXPECT_EQ(s.period, 0);
  EXPECT_TRUE(std::isnan(s.max_multiplier));
  EXPECT_DOUBLE_EQ(s.fitness, static_cast<double>(s.ode_steps) / settings.ode_steps);
  EXPECT_NE(s.failure.find("the ODE walk from the start ended"), std::string::npos) << s.failure;
  // The premise: the exact model falls from this start too, and from where its walk got to Newton
  // finds an orbit.
  const KneedWalker k{kneed::mechanism_from_walker(w), {kneed::initial_state(w), false}, {}};
  const analysis::GaitSeries walk = kneed_gait_series(k, settings.walk_steps);
  EXPECT_TRUE(walk.fell);
  const analysis::StrideMap map = kneed_section_map(k), jacobian = kneed_section_jacobian(k);
  const analysis::FixedPointResult orbit =
      analysis::find_fixed_point(map, walk.sections.back(), 1, analysis::AnalysisSettings{}, &jacobian);
  ASSERT_TRUE(orbit.converged) << orbit.failure;
  EXPECT_NEAR(analysis::floquet_multipliers(orbit.jacobian, analysis::AnalysisSettings{}).max_modulus, 3.41, 0.01);
}

// With unbounded friction the ODE walker of the steepest pushed walker walks another gait than the
// exact model's period-1 orbit (period 2 at dt 0.001, docs/certify.md): its period-1 orbit, if
// Newton finds one, is not the exact model's.  With Coulomb friction both models walk the same
// period-1 gait (max |λ| 0.687 ODE, 0.688 exact at dt 0.001) and it counts.
TEST(StabilityFitness, AnOrbitCountsOnlyWhenBothModelsWalkIt) {
  const Walker w = pdw_test::load_shipped_walker("evolved-curriculum-slope0.1974.json", true);
  StabilitySettings settings;
  settings.ode_steps = 60;  // enough to settle (max |λ| 0.69), and the test stays short
  const StabilityScore other = stability_score(w, evaluation_sim(0), settings);
  EXPECT_EQ(other.ode_steps, settings.ode_steps) << other.failure;
  EXPECT_EQ(other.steps, settings.walk_steps) << other.failure;
  EXPECT_NEAR(other.exact_max_multiplier, 0.688, 1e-3);
  EXPECT_EQ(other.period, 0);
  EXPECT_DOUBLE_EQ(other.fitness, 2.0);
  EXPECT_FALSE(other.failure.empty());
  const StabilityScore same = stability_score(w, evaluation_sim(1000), settings);
  EXPECT_EQ(same.period, 1) << same.failure;
  EXPECT_LT(same.orbit_distance, settings.orbit_tolerance);
  EXPECT_LT(same.end_distance, settings.orbit_tolerance);
  EXPECT_NEAR(same.exact_max_multiplier, 0.688, 1e-3);
  EXPECT_NEAR(same.ode_max_multiplier, 0.688, 0.02);  // at the evaluations' dt 0.005
  EXPECT_EQ(same.max_multiplier, std::max(same.ode_max_multiplier, same.exact_max_multiplier));
  EXPECT_GE(same.fitness, 3.0 + 2.0 * (1.0 - same.max_multiplier));
}

// The pushed walker of slope 0.05 walks onto its period-1 orbit (max |λ| 0.42) from its start: 8
// steps in, both walks are still 7e-4 from it (> the 1e-4 a settled walk is within), 20 steps in,
// 2e-8.  A walk that has not converged onto the orbit Newton finds is not walking it yet, and earns
// its steps only; the same walk a little longer earns the orbit.
TEST(StabilityFitness, AWalkThatHasNotSettledOnItsOrbitEarnsNoOrbit) {
  StabilitySettings settings;
  settings.margin_steps = 0;  // the settle rung is the point here
  settings.ode_steps = settings.walk_steps = 8;
  const StabilityScore early = stability_score(pdw_test::load_shipped_walker("slope0.05-push.json", true), evaluation_sim(1000), settings);
  EXPECT_EQ(early.steps, 8) << early.failure;
  EXPECT_NEAR(early.exact_max_multiplier, 0.4224, 1e-3);  // the orbit is found...
  EXPECT_GT(early.end_distance, settings.settle_tolerance);  // ...but a walk is not on it yet
  EXPECT_EQ(early.period, 0);
  EXPECT_TRUE(std::isnan(early.max_multiplier));
  EXPECT_DOUBLE_EQ(early.fitness, 2.0);
  EXPECT_EQ(early.failure.rfind("the walks do not settle on their period-1 orbits", 0), 0u) << early.failure;
  settings.ode_steps = settings.walk_steps = 20;
  const StabilityScore settled = stability_score(pdw_test::load_shipped_walker("slope0.05-push.json", true), evaluation_sim(1000), settings);
  EXPECT_LT(settled.end_distance, settings.settle_tolerance) << settled.failure;
  EXPECT_EQ(settled.period, 1);
  EXPECT_DOUBLE_EQ(settled.fitness, 3.0 + 2.0 * (1.0 - settled.max_multiplier));
}

// The from-rest walker of slope 0.12 walks period 2 up to 0.12185, where its gait doubles into
// period 4, stable up to the next doubling at 0.12512 (the exact model, docs/sweep.md).  At 0.1235
// it falls from rest; from θ 0.29 and a push of 0.12 rad/s both models walk onto the period-4 gait
// (pdw analyse: period 4 in ODE at dt 0.005 and in the exact model, max |λ| 0.074).  The score
// counts it; with the ladder's old periods (max_period 2) it has no orbit of the walk's period.
TEST(StabilityFitness, APeriodFourGaitScoresItsPeriodFourOrbit) {
  Walker w = pdw_test::load_shipped_walker("evolved-stability-rest-slope0.12.json", true);
  w.slope = 0.1235;
  w.genes.theta = 0.29;
  w.options.initial_push = 0.12;
  StabilitySettings settings;
  settings.margin_steps = 0;  // the orbit is the point here
  const StabilityScore s = stability_score(w, evaluation_sim(1000), settings);
  EXPECT_EQ(s.period, 4) << s.failure;
  EXPECT_NEAR(s.exact_max_multiplier, 0.0743, 1e-3);
  EXPECT_LT(s.orbit_distance, settings.orbit_tolerance);
  EXPECT_DOUBLE_EQ(s.fitness, 3.0 + 2.0 * (1.0 - s.max_multiplier));
  settings.max_period = 2;
  const StabilityScore two = stability_score(w, evaluation_sim(1000), settings);
  EXPECT_EQ(two.steps, settings.walk_steps) << two.failure;
  EXPECT_EQ(two.period, 0);
  EXPECT_LE(two.fitness, 2.0) << two.failure;
}

TEST(StabilityFitness, TheWalkerProblemInStabilityModeScoresGenomesSo) {
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json", true);
  WalkerProblemSettings ps;
  ps.slope = w.slope;
  ps.gravity = w.gravity;
  ps.evolve_push = true;
  ps.theta_max = 0.6;
  ps.sim = evaluation_sim(1000);
  ps.fitness = FitnessMode::stability;
  const WalkerProblem problem(ps);
  const ga::Evaluation e = problem.evaluate(problem.genome(w), {});
  const StabilityScore s = stability_score(w, ps.sim, ps.stability);
  EXPECT_DOUBLE_EQ(e.fitness, s.fitness);
  EXPECT_EQ(WalkerMetrics::from(e.metrics)->steps, ps.stability.ode_steps);  // the ODE walk's
  EXPECT_DOUBLE_EQ(WalkerMetrics::from(e.metrics)->distance, s.ode_distance);
  EXPECT_EQ(e.outcome, static_cast<int>(Outcome::walking));
  EXPECT_EQ(parse_fitness_mode("stability"), FitnessMode::stability);
  EXPECT_THROW(parse_fitness_mode("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::evolve

namespace pdw::evolve {
namespace {

// The ladder's periods before stability.max_period (commit 4e0b6c3^, stability_fitness.cpp), word
// for word: 1 and 2, the one the walk's last section repeats more closely first.
std::vector<int> periods_before_max_period(const analysis::GaitSeries& walk) {
  const auto& x = walk.sections;
  const auto spread = [&](std::size_t k) {
    return x.size() > k ? (x.back() - x[x.size() - 1 - k]).cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  };
  return spread(2) < spread(1) ? std::vector{2, 1} : std::vector{1, 2};
}

// A run made before max_period resumes with max_period 2 and the closest-lag rule
// (keys_added_later.hpp): on the exact walks of walkers of periods 1, 2 and 4, from their starts
// and cut short, that rule tries the old periods in the old order.  Today's rule with max_period 2
// is not the old one: a period-1 walk whose multiplier is negative repeats more closely after two
// steps, which the old rule tried first (Newton on P^2, then reduced).
TEST(StabilityFitness, TheClosestLagRuleOverTwoLagsIsTheRuleBeforeMaxPeriod) {
  int walks = 0, differ = 0;
  for (const char* name : {"slope0.05-push", "slope0.1-push", "evolved-rest-pushfamily-slope0.1", "evolved-stability-rest-slope0.12",
                           "frontier-push-slope0.23", "frontier-rest-slope0.1431"}) {
    const Walker w = pdw_test::load_shipped_walker(std::string(name) + ".json", true);
    const KneedWalker k{kneed::mechanism_from_walker(w), {kneed::initial_state(w), false}, {}};
    for (int steps : {1, 2, 5, 20, 100}) {
      const analysis::GaitSeries walk = kneed_gait_series(k, steps);
      ++walks;
      EXPECT_EQ(walk_periods(walk, 2, 1e-4, PeriodRule::closest_lag), periods_before_max_period(walk)) << name << ", " << steps;
      differ += walk_periods(walk, 2, 1e-4) != periods_before_max_period(walk);
    }
  }
  EXPECT_EQ(walks, 30);
  EXPECT_GT(differ, 0) << "max_period 2 under today's rule is the old rule on these walks";
}

}  // namespace
}  // namespace pdw::evolve
