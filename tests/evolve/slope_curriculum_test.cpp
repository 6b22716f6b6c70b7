// The slope curriculum as a function: per-step bounds, steps that count only when robust, the
// stalled step's own winner, and which winner becomes the run's.
#include "evolve/slope_curriculum.hpp"

#include <gtest/gtest.h>

#include "evolve/evolution_run.hpp"
#include "experiment_configs.hpp"
#include "memory_store.hpp"

namespace pdw::evolve {
namespace {

std::vector<double> genome_of(const Walker& w) {
  const auto g = to_array(w.genes);
  std::vector<double> out(g.begin(), g.end());
  out.push_back(w.options.initial_push);
  return out;
}

TEST(SlopeCurriculum, PhaseNamesCarryTheLoweredBounds) {
  SlopeCurriculum c;
  c.slopes = {0.1, 0.1974};
  EXPECT_EQ(curriculum_phase(c, 1), "slope-0.1974");
  c.push_max = {0.6, 0.0};
  c.theta_max = {0.4, 0.3};
  EXPECT_EQ(curriculum_phase(c, 0), "slope-0.1-push-0.6-theta-0.4");
  EXPECT_EQ(curriculum_phase(c, 1), "slope-0.1974-push-0-theta-0.3");
}

TEST(SlopeCurriculum, LowersThePushBoundAndStartsFromTheStartWalker) {
  auto config = pdw_test::seeded_config();
  config.threads = 2;
  config.curriculum.slopes = {0.05, 0.05};
  config.curriculum.push_max = {0.6, 0.0};
  config.curriculum.generations_per_slope = 1;
  config.curriculum.advance_steps = 2;
  config.curriculum.advance_robust = true;
  pdw_test::MemoryStore store;
  run_evolution(config, store);

  ASSERT_EQ(store.curriculum.size(), 2u);
  const auto& first = store.curriculum[0];
  EXPECT_EQ(first.slope, 0.05);
  EXPECT_EQ(first.push_max, 0.6);
  EXPECT_EQ(first.theta_max, 0.6);
  EXPECT_EQ(first.generations, 0u);  // the start walker walks and is robust: no generation needed
  EXPECT_TRUE(first.reached);
  EXPECT_EQ(store.curriculum[1].push_max, 0.0);

  // Generation 0 of the first step: individual 0 is the start walker's genome, bit for bit.
  const auto& start = store.generations.at("slope-0.05-push-0.6").front();
  EXPECT_EQ(start.population[0].genes, genome_of(config.start_from[0].walker));
  // The second step's bound is 0: every carried-over genome had its push clamped to 0.
  for (const auto& ind : store.generations.at("slope-0.05-push-0").front().population) EXPECT_EQ(ind.genes[11], 0.0);

  // The run's winner is the steepest reached step's (a stalled step keeps its own, reached = false).
  const std::string promoted = store.curriculum[1].reached ? "slope-0.05-push-0" : "slope-0.05-push-0.6";
  EXPECT_EQ(store.promoted, promoted);
  EXPECT_EQ(store.winners.at("slope-0.05-push-0.6").winner.curriculum_step, 0u);
  EXPECT_EQ(store.winners.at("slope-0.05-push-0").winner.reached.value_or(true), store.curriculum[1].reached);
  // Each step's winner is saved with its own config: slope and bounds of the step.
  EXPECT_EQ(store.winners.at("slope-0.05-push-0").config.problem.push_max, 0.0);
}

TEST(SlopeCurriculum, WithAdvanceRobustAWalkerThatOnlyWalksAtItsOwnDtDoesNotAdvance) {
  // At dt 0.1 no walker takes 2 steps, so the robustness check fails every candidate.
  auto config = pdw_test::seeded_config(0.6, 0.1);
  config.curriculum.slopes = {0.05, 0.06};
  config.curriculum.generations_per_slope = 2;
  config.curriculum.advance_steps = 2;
  config.curriculum.advance_robust = true;
  pdw_test::MemoryStore store;
  try {
    run_evolution(config, store);
    FAIL() << "a curriculum stalled at its first slope must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "slope curriculum: no walker passed the robustness check with 2 steps at the first slope 0.05 "
              "(its best walker: memory:slope-0.05/winner)");
  }
  ASSERT_EQ(store.curriculum.size(), 1u);  // all generations used, not reached
  EXPECT_EQ(store.curriculum[0].generations, 2u);
  EXPECT_FALSE(store.curriculum[0].reached);
  // The stalled step still leaves its best walker, marked as not reached.
  const auto& stalled = store.winners.at("slope-0.05").winner;
  EXPECT_EQ(stalled.reached, false);
  EXPECT_FALSE(stalled.robust);
  EXPECT_EQ(store.promoted, "(none)");
}

TEST(SlopeCurriculum, AStartWalkerAboveTheFirstStepsLoweredBoundIsClampedOntoIt) {
  // The start walker's θ is 0.6, the run's range; the first step allows 0.59 (a continuation
  // restarted where one stopped): it starts at 0.59 instead of being refused.
  auto config = pdw_test::seeded_config();
  config.curriculum.slopes = {0.05};
  config.curriculum.theta_max = {0.59};
  config.curriculum.generations_per_slope = 1;
  config.curriculum.advance_steps = 1;
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  const Walker& seed = config.start_from[0].walker;
  ASSERT_GT(seed.genes.theta, 0.59);
  auto expected = genome_of(seed);
  ASSERT_EQ(std::string(theta_gene.name), "theta");
  expected[10] = 0.59;
  EXPECT_EQ(store.generations.at("slope-0.05-theta-0.59").front().population[0].genes, expected);
}

}  // namespace
}  // namespace pdw::evolve
