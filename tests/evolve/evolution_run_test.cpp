// The evolution run as a function: resuming continues the identical run, whatever the thread
// count; start walkers seed generation 0; the goal stops early; the paper's final step never loses
// the GA's best.  One test keeps the run in a folder (io::RunFolder) and compares the files.
#include "evolve/evolution_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "evolve/resume_check.hpp"
#include "evolve/stability_fitness.hpp"
#include "experiment_configs.hpp"
#include "ga/state_fingerprint.hpp"
#include "io/experiment_config_toml.hpp"
#include "evolve/walker_metrics.hpp"
#include "io/run_folder.hpp"
#include "memory_store.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::evolve {
namespace {

namespace fs = std::filesystem;
using ga::testing::fingerprint;

RunOptions resuming() {
  RunOptions o;
  o.resume = true;
  return o;
}

TEST(EvolutionRun, ResumingAnInterruptedRunGivesTheUninterruptedOneOnAnyThreadCount) {
  auto config = pdw_test::tiny_config();
  config.ga.generations = 3;
  config.threads = 1;
  pdw_test::MemoryStore straight;
  const EvolveOutcome a = run_evolution(config, straight);

  config.threads = 2;
  config.ga.generations = 1;
  pdw_test::MemoryStore interrupted;
  run_evolution(config, interrupted);
  ASSERT_EQ(interrupted.last("").generation, 1u);
  config.ga.generations = 3;
  const EvolveOutcome b = run_evolution(config, interrupted, resuming());

  EXPECT_EQ(fingerprint(straight.last("")), fingerprint(interrupted.last("")));
  EXPECT_EQ(straight.last("").generation, 3u);
  EXPECT_EQ(to_array(a.walker.genes), to_array(b.walker.genes));
  EXPECT_EQ(a.best_steps, b.best_steps);
  // The resumed run saved generations 0, 1, then 1 again on resuming, then 2 and 3.
  EXPECT_EQ(interrupted.generations.at("").size(), 5u);
}

std::string resume_refusal(ExperimentConfig config, const std::function<void(ExperimentConfig&)>& change) {
  config.ga.generations = 1;
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  const std::size_t saved = store.generations.at("").size();
  change(config);
  try {
    run_evolution(config, store, resuming());
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(store.generations.at("").size(), saved) << "a refused resume saved a generation";
    EXPECT_EQ(store.configs.size(), 1u) << "a refused resume saved its config";
    return e.what();
  }
  return "resumed";
}

// A resume carries on with the run's settings, or its outputs would mix two configs.
TEST(EvolutionRun, ResumeRefusesOtherSettingsNamingEach) {
  const auto config = pdw_test::tiny_config();
  EXPECT_EQ(resume_refusal(config, [](ExperimentConfig& c) { c.seed = 4; }),
            "resume: the run was made with other settings (memory:config):\n  ga.seed = 3 in the run, 4 now\n"
            "resume it with its own settings, or start a new run in another folder");
  EXPECT_EQ(resume_refusal(config, [](ExperimentConfig& c) {
              c.ga.population = 6;
              c.robustness.required_steps = 5;
            }),
            "resume: the run was made with other settings (memory:config):\n  ga.population = 4 in the run, 6 now\n"
            "  robustness.required_steps = 2 in the run, 5 now\nresume it with its own settings, or start a new run in another folder");
  EXPECT_NE(resume_refusal(config, [](ExperimentConfig& c) { c.problem.stages[0].max_time = 20; })
                .find("stage[0].max_time = 10.0 in the run, 20.0 now"),
            std::string::npos);
  EXPECT_NE(resume_refusal(config, [](ExperimentConfig& c) { c.start_from.push_back(pdw_test::shipped_walker("slope0.1-push.json")); })
                .find("walker.start_from = [] in the run, [\""),
            std::string::npos);
  // How far a run goes, on how many threads and whether it speculates may change: the resumed run
  // is the straight one.
  EXPECT_EQ(resume_refusal(config, [](ExperimentConfig& c) {
              c.ga.generations = 2;
              c.curriculum.generations_per_slope = 7;
              c.threads = 1;
              c.ga.speculate = !c.ga.speculate;
            }),
            "resumed");
}

// Without the config a checkpoint was made with (a store that kept none), the seed is still checked.
TEST(EvolutionRun, ResumeRefusesACheckpointOfAnotherSeed) {
  auto config = pdw_test::tiny_config();
  config.ga.generations = 0;
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  store.configs.clear();
  config.seed = 4;
  try {
    run_evolution(config, store, resuming());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "resume: checkpoint 'memory:/checkpoint' was made with seed 3, the config says 4");
  }
}

TEST(EvolutionRun, AResumedFolderHoldsTheFilesOfTheUninterruptedRun) {
  const pdw_test::TestFolder dir;
  const fs::path& base = dir.path();
  auto config = pdw_test::tiny_config();
  config.ga.generations = 3;
  io::RunFolder straight(base / "straight"), resumed(base / "resumed");
  run_evolution(config, straight);
  config.ga.generations = 1;
  run_evolution(config, resumed);
  config.ga.generations = 3;
  run_evolution(config, resumed, resuming());
  for (const char* f : {"evolution.csv", "best.json", "population.json", "checkpoint.json", "config.json"})
    EXPECT_EQ(pdw_test::file_text(base / "straight" / f), pdw_test::file_text(base / "resumed" / f)) << f;
  // timing.csv: one header, then generations 0..3 once each, the resumed run appending to its file.
  for (const char* run : {"straight", "resumed"}) {
    std::istringstream timing(pdw_test::file_text(base / run / "timing.csv"));
    std::string line;
    std::getline(timing, line);
    EXPECT_EQ(line, "generation,wall_seconds") << run;
    for (int g = 0; g <= 3; ++g) {
      ASSERT_TRUE(std::getline(timing, line)) << run;
      EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(g)) << run;
    }
    EXPECT_FALSE(std::getline(timing, line)) << run << ": " << line;
  }
}

// A run made before stability.max_period scored the orbit of period 1 or 2, the one its walk's last
// section repeats more closely first: the closest-lag rule over lags 1 and 2 (keys_added_later.hpp).
// Its echo lacks the key (read back, the key has today's default: RunFolderConfig below); resumed
// with a config that leaves the key out it goes on with the old rule, says so once, and is the
// uninterrupted run under the old rule.  The run starts from the 0.12 from-rest walker at 0.1235
// from theta 0.29 and a push of 0.12, whose walk settles on a period-4 gait (stability_fitness_test):
// the old rule finds no orbit of its period, today's scores it, so under today's rule it is another run.
TEST(EvolutionRun, ARunFromBeforeMaxPeriodResumesWithTheRuleItWasMadeWith) {
  auto config = pdw_test::tiny_config();
  StartWalker start = pdw_test::shipped_walker("evolved-stability-rest-slope0.12.json");
  start.walker.slope = config.problem.slope = 0.1235;
  start.walker.genes.theta = 0.29;
  start.walker.options.initial_push = 0.12;
  config.start_from = {start};
  config.problem.fitness = FitnessMode::stability;
  config.problem.stability.margin_steps = 1;
  config.ga.population = 2;
  config.ga.mutation_rate = 1e-6;  // the children walk the start's period-4 gait too: the resumed generation is scored by the rule
  config.threads = 1;
  auto old_rule = config;
  old_rule.problem.stability.max_period = 2;
  old_rule.problem.stability.period_rule = PeriodRule::closest_lag;

  ASSERT_NE(stability_score(start.walker, config.problem.sim, config.problem.stability).fitness,
            stability_score(start.walker, config.problem.sim, old_rule.problem.stability).fitness)
      << "the rule makes no difference here";

  pdw_test::MemoryStore straight, resumed;
  const EvolveOutcome a = run_evolution(old_rule, straight);
  old_rule.ga.generations = 0;
  run_evolution(old_rule, resumed);
  resumed.configs.back().problem.stability = config.problem.stability;  // the echo read without the keys
  resumed.lacks = {"stability.max_period"};

  std::vector<std::string> notes;
  RunOptions o = resuming();
  o.on_note = [&](const std::string& note) { notes.push_back(note); };
  const EvolveOutcome b = run_evolution(config, resumed, o);
  EXPECT_EQ(notes, std::vector<std::string>{"checkpoint predates stability.max_period: resuming with stability.max_period = 2, "
                                            "stability.period_rule = \"closest-lag\", the rule it was made with (the orbit of "
                                            "period 1 or 2, the one the walk's last section repeats more closely first)"});
  EXPECT_EQ(fingerprint(straight.last("")), fingerprint(resumed.last("")));
  EXPECT_EQ(to_array(a.walker.genes), to_array(b.walker.genes));
  EXPECT_EQ(resumed.configs.back().problem.stability.max_period, 2);  // what the run's files now say
  EXPECT_EQ(resumed.configs.back().problem.stability.period_rule, PeriodRule::closest_lag);
}

// An echo without a key added later reads as today's default, and the folder says it lacks the key.
TEST(EvolutionRun, RunFolderConfigNamesTheKeysAddedLaterItsEchoLacks) {
  const pdw_test::TestFolder dir;
  const fs::path& base = dir.path();
  io::RunFolder folder(base);
  folder.save_config(pdw_test::tiny_config());
  const auto recent = folder.load_config();
  ASSERT_TRUE(recent);
  EXPECT_TRUE(recent->lacks.empty());
  auto echo = nlohmann::json::parse(pdw_test::file_text(base / "config.json"));
  ASSERT_EQ(echo["stability"].erase("max_period") + echo["stability"].erase("period_rule"), 2u);
  std::ofstream(base / "config.json") << echo.dump(2) << "\n";
  const auto old = folder.load_config();
  ASSERT_TRUE(old);
  EXPECT_EQ(old->lacks, std::vector<std::string>{"stability.max_period"});
  EXPECT_EQ(old->config.problem.stability.max_period, 8);
}

// Where the echo of a stability run lacks a key added later, the run has the key's legacy settings,
// and so has a config that holds today's defaults for them, on this resume and the next (the echo
// then holds them); a config that sets them otherwise is refused by name; a run the key does not
// change (distance fitness) resumes as it is.
TEST(EvolutionRun, AKeyTheRunPredatesTakesItsLegacySettingsUnlessTheConfigSetsThem) {
  auto stability = pdw_test::tiny_config();
  stability.problem.fitness = FitnessMode::stability;
  const ResumeSettings plain = resume_settings({stability, {"stability.max_period"}}, stability);
  EXPECT_EQ(plain.run.problem.stability.max_period, 2);
  EXPECT_EQ(plain.run.problem.stability.period_rule, PeriodRule::closest_lag);
  EXPECT_EQ(plain.now.problem.stability.max_period, 2);
  EXPECT_EQ(plain.now.problem.stability.period_rule, PeriodRule::closest_lag);
  ASSERT_EQ(plain.notes.size(), 1u);
  EXPECT_EQ(plain.notes[0].rfind("checkpoint predates stability.max_period: resuming with stability.max_period = 2, ", 0), 0u);
  EXPECT_TRUE(settings_changed_since(plain.run, plain.now).empty());

  const ResumeSettings next = resume_settings({plain.now, {}}, stability);
  EXPECT_TRUE(settings_changed_since(next.run, next.now).empty());
  EXPECT_EQ(next.now.problem.stability.max_period, 2);
  EXPECT_EQ(next.notes, std::vector<std::string>{"the run was made with the rule before stability.max_period: resuming with "
                                                 "stability.max_period = 2, stability.period_rule = \"closest-lag\" (the orbit "
                                                 "of period 1 or 2, the one the walk's last section repeats more closely first)"});

  auto four = stability;
  four.problem.stability.max_period = 4;
  const ResumeSettings set = resume_settings({stability, {"stability.max_period"}}, four);
  EXPECT_TRUE(set.notes.empty());
  EXPECT_EQ(settings_changed_since(set.run, set.now),
            (std::vector<std::string>{"stability.max_period = 2 in the run, 4 now",
                                      "stability.period_rule = \"closest-lag\" in the run, \"smallest-repeat\" now"}));
  // An echo with the key was made with today's rule whatever its value.
  const ResumeSettings recent = resume_settings({four, {}}, four);
  EXPECT_EQ(recent.run.problem.stability.max_period, 4);
  EXPECT_TRUE(recent.notes.empty());

  const auto distance = pdw_test::tiny_config();
  const ResumeSettings paper = resume_settings({distance, {"stability.max_period"}}, distance);
  EXPECT_EQ(paper.run.problem.stability.max_period, 8);
  EXPECT_EQ(paper.now.problem.stability.max_period, 8);
  EXPECT_TRUE(paper.notes.empty());
}

TEST(EvolutionRun, TheConfigJsonARunWritesReproducesItBitForBit) {
  const pdw_test::TestFolder dir;
  const fs::path& base = dir.path();
  auto config = pdw_test::seeded_config();
  config.ga.generations = 2;
  config.curriculum.slopes = {0.05, 0.055};
  config.curriculum.generations_per_slope = 1;
  config.curriculum.advance_steps = 2;
  io::RunFolder first(base / "first"), again(base / "again");
  run_evolution(config, first);
  run_evolution(io::load_experiment_config(base / "first" / "config.json"), again);
  for (const char* f : {"config.json", "curriculum.csv", "best.json", "slope-0.05/evolution.csv", "slope-0.05/best.json",
                        "slope-0.05/population.json", "slope-0.05/checkpoint.json"})
    EXPECT_EQ(pdw_test::file_text(base / "first" / f), pdw_test::file_text(base / "again" / f)) << f;
}

TEST(EvolutionRun, SeveralStartWalkersTakeTurnsInGenerationZero) {
  auto config = pdw_test::seeded_config();
  config.ga.generations = 0;
  config.start_from.push_back(pdw_test::shipped_walker("slope0.1-push.json"));
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  const auto& population = store.last("").population;
  ASSERT_EQ(population.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Walker& w = config.start_from[i % 2].walker;
    const auto genes = to_array(w.genes);
    ASSERT_EQ(population[i].genes.size(), 12u);
    if (i < 2) {  // the walkers themselves, then mutated clones of them in turn
      EXPECT_TRUE(std::equal(genes.begin(), genes.end(), population[i].genes.begin())) << i;
      EXPECT_EQ(population[i].genes[11], w.options.initial_push) << i;
    }
  }
}

TEST(EvolutionRun, AStartWalkerOutsideTheRangesIsAnErrorNamingIt) {
  auto config = pdw_test::seeded_config(0.5);
  config.start_from = {pdw_test::shipped_walker("evolved-curriculum-slope0.21.json")};
  pdw_test::MemoryStore store;
  try {
    run_evolution(config, store);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("evolved-curriculum-slope0.21.json': theta = 0.54"), std::string::npos) << m;
    EXPECT_NE(m.find("outside this run's range [0, 0.5]"), std::string::npos) << m;
  }
}

TEST(EvolutionRun, TheGoalStopsTheRunOnceTheBestWalkerWalksThatFar) {
  auto config = pdw_test::seeded_config();
  config.ga.generations = 50;
  config.goal_steps = 2;  // the start walker already walks 2 steps in 20 time units
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  EXPECT_EQ(store.last("").generation, 0u);
  EXPECT_GE(best_steps(store.last("")), 2);
}

TEST(EvolutionRun, ARefinedWalkerThatIsNotRobustDoesNotReplaceTheGasBest) {
  // At second_dt 0.1 no walker takes 2 steps, so neither the GA's best nor the refined one is robust.
  auto config = pdw_test::seeded_config(0.6, 0.1);
  config.ga.generations = 0;
  config.refine.generations = 2;
  config.refine.max_time = 20.0;
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  ASSERT_EQ(store.last("refine").generation, 2u);
  const Winner& w = store.winners.at("").winner;
  ASSERT_TRUE(w.refined);
  EXPECT_FALSE(w.refined->robust);
  // The winner is the GA's: equation 2's fitness (the walker moves forward), not the refinement's
  // −⟨ΔZ⟩, which is never positive.
  EXPECT_GT(w.fitness, 0.0);
  EXPECT_EQ(w.fitness, ga::current_best(store.last("")).individual.evaluation.fitness);
}

TEST(EvolutionRun, WithCertifyRequiredTheWinnerCarriesItsCertificate) {
  auto config = pdw_test::seeded_config();  // slope0.05-push at its own slope: certified there
  config.ga.generations = 0;
  config.certify.required = true;
  pdw_test::MemoryStore store;
  const EvolveOutcome out = run_evolution(config, store);
  const Winner& w = store.winners.at("").winner;
  ASSERT_TRUE(w.certificate);
  EXPECT_EQ(w.robust, w.robustness.passed && w.certificate->certified) << w.certificate->verdict_line();
  ASSERT_TRUE(out.certificate);
  EXPECT_EQ(out.certificate->certified, w.certificate->certified);
}

TEST(EvolutionRun, ARobustWinnerThatIsNotCertifiedDoesNotCount) {
  // evolved-rest-slope0.15 walks its first steps at its slope (robust at 2 steps) and falls after
  // 4, so its ODE walk has no period.
  auto config = pdw_test::seeded_config();
  config.problem.slope = 0.15;
  config.start_from = {pdw_test::shipped_walker("counterexamples/evolved-rest-slope0.15.json")};
  config.problem.evolve_push = false;
  config.ga.population = 2;
  config.ga.generations = 0;
  config.certify.required = true;
  pdw_test::MemoryStore store;
  run_evolution(config, store);
  const Winner& w = store.winners.at("").winner;
  ASSERT_TRUE(w.certificate);
  EXPECT_TRUE(w.robustness.passed);
  EXPECT_FALSE(w.certificate->certified);
  ASSERT_NE(w.certificate->first_failure(), nullptr);
  EXPECT_EQ(w.certificate->first_failure()->name, "periodic");
  EXPECT_FALSE(w.robust);
}

}  // namespace
}  // namespace pdw::evolve
