#include "evolve/walker_problem.hpp"

#include <gtest/gtest.h>

#include "ga/algorithm.hpp"
#include "ga/thread_evaluator.hpp"
#include "shared/walkers.hpp"

namespace pdw::evolve {
namespace {

// The slope-0.05 walker's problem: push evolved, θ up to 0.6, one stage of `max_time`.
WalkerProblemSettings slope005_problem(double dt, double max_time) {
  WalkerProblemSettings s;
  s.slope = 0.05;
  s.evolve_push = true;
  s.theta_max = 0.6;
  s.sim.dt = dt;
  s.stages = {{max_time, 0, {1, 1, 1, 1}}};
  return s;
}

std::vector<double> slope005_genome() {
  std::vector<double> genes(pdw_test::slope005_genes.begin(), pdw_test::slope005_genes.end());
  genes.push_back(pdw_test::slope005_push);
  return genes;
}

TEST(Fitness, IsEquationTwo) {
  SimResult r;
  r.distance = 3.0;
  r.hip_dz_max = 0.5;
  r.hip_dz_mean = 0.25;
  r.lateral = 0.1;
  EXPECT_DOUBLE_EQ(fitness(r, {2.0, 3.0, 4.0, 5.0}), 2 * 3.0 - 3 * 0.5 - 4 * 0.25 - 5 * 0.1);
}

SimResult with_heel_strikes(const std::vector<double>& times) {
  SimResult r;
  for (double t : times) r.events.push_back({GaitEventKind::heel_strike, t});
  r.events.push_back({GaitEventKind::knee_strike, 0.5});  // other events do not count
  return r;
}

TEST(Fitness, StepIrregularityIsZeroForPeriodOneAndTwoAndSumsTheWandering) {
  EXPECT_EQ(step_irregularity(with_heel_strikes({0, 4, 8, 12, 16, 20, 24, 28})), 0.0);
  EXPECT_EQ(step_irregularity(with_heel_strikes({0, 3, 8, 11, 16, 19, 24, 27, 32})), 0.0);  // 3, 5, 3, 5, ...
  // Periods 4, 4, 4, 4, 5, 3, 4: second half from n = 3: |4-4| + |5-4| + |3-5| + |4-3| = 4 (k = 1);
  // k = 2: |4-4| + |5-4| + |3-4| + |4-5| = 3, the better.
  EXPECT_DOUBLE_EQ(step_irregularity(with_heel_strikes({0, 4, 8, 12, 16, 21, 24, 28})), 3.0);
  EXPECT_EQ(step_irregularity(with_heel_strikes({0, 4, 9, 12, 16})), 0.0);  // too few steps to judge
  SimResult r = with_heel_strikes({0, 4, 8, 12, 16, 21, 24, 28});
  r.distance = 10.0;
  EXPECT_EQ(fitness(r, {1, 0, 0, 0, 0}), 10.0);
  EXPECT_DOUBLE_EQ(fitness(r, {1, 0, 0, 0, 2}), 10.0 - 2 * 3.0);
}

TEST(WalkerProblem, BoundsAreSection51AndThePushGene) {
  WalkerProblemSettings s;
  EXPECT_EQ(WalkerProblem(s).dimension(), 11u);
  s.evolve_push = true;
  s.theta_max = 0.6;
  const WalkerProblem p(s);
  const auto b = p.bounds();
  ASSERT_EQ(b.lo.size(), 12u);
  EXPECT_EQ(b.hi[10], 0.6);   // θ widened
  EXPECT_EQ(b.lo[0], 0.1);    // sphere radius
  EXPECT_EQ(b.hi[11], 0.6);   // push
  s.push_max = 0.0;  // a push curriculum's last step: from rest
  EXPECT_EQ(WalkerProblem(s).bounds().hi[11], 0.0);
}

TEST(WalkerProblem, EvaluatesTheWalkerTheGenesDescribe) {
  WalkerProblemSettings s = slope005_problem(0.001, 40.0);
  const WalkerProblem p(s);
  const std::vector<double> genes = slope005_genome();
  const ga::Evaluation e = p.evaluate(genes, {0, 0});
  Walker w = p.walker(genes);
  EXPECT_EQ(w.options.initial_push, 0.3106);
  SimSettings sim = p.stage_sim(0);
  const SimResult r = simulate(w, sim);
  EXPECT_EQ(e.fitness, fitness(r, s.stages[0].weights));
  ASSERT_TRUE(WalkerMetrics::from(e.metrics));
  EXPECT_EQ(WalkerMetrics::from(e.metrics)->steps, r.steps);
  EXPECT_GT(r.steps, 5);
  EXPECT_FALSE(e.failed);
  EXPECT_EQ(e.outcome, static_cast<int>(Outcome::walking));
}

TEST(WalkerProblem, SlopeOffsetsAverageTheFitnessAndReportTheFewestSteps) {
  WalkerProblemSettings s = slope005_problem(0.005, 40.0);
  s.slope_offsets = {0.0, 0.25};  // at 0.3 the slope-0.05 walker falls at once
  const WalkerProblem p(s);
  const std::vector<double> genes = slope005_genome();
  const ga::Evaluation e = p.evaluate(genes, {0, 0});
  Walker w = p.walker(genes);
  const SimResult gentle = simulate(w, p.stage_sim(0));
  w.slope = 0.3;
  const SimResult steep = simulate(w, p.stage_sim(0));
  ASSERT_GT(gentle.steps, steep.steps);
  EXPECT_EQ(e.fitness, (fitness(gentle, s.stages[0].weights) + fitness(steep, s.stages[0].weights)) / 2);
  const auto m = WalkerMetrics::from(e.metrics);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->steps, steep.steps);
  EXPECT_EQ(m->distance, steep.distance);
  EXPECT_EQ(m->sim_time, gentle.sim_time + steep.sim_time);
  EXPECT_EQ(e.outcome, static_cast<int>(steep.outcome));
  EXPECT_EQ(p.cost_hint(e), m->sim_time);  // a child costs what its parent's simulations took
  EXPECT_EQ(p.genome(p.walker(genes)), genes);
}

TEST(WalkerProblem, ABlowUpIsAFailure) {
  WalkerProblemSettings s = slope005_problem(0.5, 10.0);  // absurd dt: the joints pull apart; an explosion must not score
  // With unbounded friction the feet cannot slip, so the step's error goes into the joints; with
  // Coulomb friction (the default) the feet slide and the walker merely falls.
  s.sim.coulomb_friction = 0;
  const WalkerProblem p(s);
  const std::vector<double> genes = slope005_genome();
  const ga::Evaluation e = p.evaluate(genes, {0, 0});
  EXPECT_EQ(e.outcome, static_cast<int>(Outcome::blew_up));
  EXPECT_TRUE(e.failed);
}

TEST(WalkerProblem, GaRunIsIdenticalOnOneAndTwoThreads) {
  WalkerProblemSettings s;
  s.slope = 0.1;
  s.evolve_push = true;
  s.theta_max = 0.6;
  s.sim.dt = 0.005;
  s.stages = {{20.0, 0, {1, 1, 1, 1}}};
  const WalkerProblem p(s);
  ga::GaSettings g;
  g.population = 8;
  g.generations = 2;
  auto run = [&](std::size_t threads) {
    ga::ThreadEvaluator ev(p, threads);
    return ga::run(p, g, 42, ev);
  };
  const ga::GaState a = run(1), b = run(2);
  ASSERT_EQ(a.population.size(), b.population.size());
  for (std::size_t i = 0; i < a.population.size(); ++i) {
    EXPECT_EQ(a.population[i].genes, b.population[i].genes);
    EXPECT_EQ(a.population[i].evaluation.fitness, b.population[i].evaluation.fitness);
  }
}

}  // namespace
}  // namespace pdw::evolve
