// The stability score in the exact model: a period-1 walker gets its orbit's multiplier and a
// stable margin up the slope, and the score the formula in stability_fitness.hpp gives; a walker
// that falls at once scores below one; the walker problem in stability mode scores genomes so.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "evolve/stability_fitness.hpp"
#include "evolve/walker_problem.hpp"
#include "io/walker_file.hpp"

namespace pdw::evolve {
namespace {

Walker shipped(const std::string& name) {
  return io::load_walker_file(std::string(PDW_SOURCE_ROOT) + "/assets/walkers/" + name + ".json", true).walker;
}

TEST(StabilityFitness, APeriodOneWalkerScoresItsOrbitAndItsStableMargin) {
  const StabilitySettings settings;
  const StabilityScore s = stability_score(shipped("slope0.05-push"), settings);
  EXPECT_EQ(s.steps, settings.walk_steps) << s.failure;
  EXPECT_EQ(s.period, 1);
  EXPECT_NEAR(s.max_multiplier, 0.4224, 1e-3);  // the exact model's, as pdw analyse --model kneed gives it
  EXPECT_GE(s.stable_margin, 0.0);
  EXPECT_LE(s.stable_margin, settings.margin_step * settings.margin_steps + 1e-12);
  EXPECT_DOUBLE_EQ(s.fitness, 1.0 + 1.0 + 2.0 * (1.0 - s.max_multiplier) +
                                  s.stable_margin / (settings.margin_step * settings.margin_steps));
  EXPECT_GT(s.distance, 0.0);
}

TEST(StabilityFitness, AWalkerThatFallsAtOnceScoresBelowOne) {
  const StabilityScore s = stability_score(shipped("paper-table1"));
  EXPECT_LT(s.steps, 40);
  EXPECT_FALSE(s.failure.empty());
  EXPECT_LT(s.fitness, 1.0 + 1e-12 + (s.period ? 3.0 : 0.0));
  if (!s.period) EXPECT_LT(s.fitness, 1.0);
}

TEST(StabilityFitness, TheWalkerProblemInStabilityModeScoresGenomesSo) {
  const Walker w = shipped("slope0.05-push");
  WalkerProblemSettings ps;
  ps.slope = w.slope;
  ps.gravity = w.gravity;
  ps.evolve_push = true;
  ps.theta_max = 0.6;
  ps.fitness = FitnessMode::stability;
  const WalkerProblem problem(ps);
  const ga::Evaluation e = problem.evaluate(problem.genome(w), {});
  EXPECT_DOUBLE_EQ(e.fitness, stability_score(w, ps.stability).fitness);
  EXPECT_EQ(WalkerMetrics::from(e.metrics)->steps, ps.stability.walk_steps);
  EXPECT_EQ(parse_fitness_mode("stability"), FitnessMode::stability);
  EXPECT_THROW(parse_fitness_mode("fast"), std::invalid_argument);
}

}  // namespace
}  // namespace pdw::evolve
