// An evolution run's folder: which file each save writes, and what best.json's report holds.
#include "io/run_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/ga_checkpoint.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

namespace fs = std::filesystem;

ga::GaState small_state(std::size_t generation) {
  ga::GaState s;
  s.seed = 7;
  s.rng = {1, 2, 3, 4};
  s.generation = generation;
  s.metric_names = {"steps"};
  s.outcome_names = {"walking", "exception"};
  s.outcome_totals = {2, 0};
  s.population = {{{0.5, 0.25}, {1.5, {3}, 0, false}}};
  s.best_per_stage = {{0, 0, s.population[0]}};
  for (std::size_t g = 0; g <= generation; ++g) s.history.push_back({g, 0, "walk", 1.5, 1.5, 0.0, {3}, {1, 0}, 0, 1, g + 1, false});
  return s;
}

TEST(RunFolder, GenerationsGoToThePhasesFolderAndTimingIsCarriedOn) {
  const pdw_test::TestFolder scratch;
  const fs::path& dir = scratch.path();
  RunFolder folder(dir);
  folder.save_generation("slope-0.1", small_state(0), 0.5);
  folder.save_generation("slope-0.1", small_state(1), 0.25);
  folder.save_generation("slope-0.1", small_state(1), std::nullopt);  // a resume: no timing row
  EXPECT_EQ(pdw_test::file_text(dir / "slope-0.1" / "timing.csv"), "generation,wall_seconds\n0,0.5\n1,0.25\n");
  EXPECT_EQ(pdw_test::file_text(dir / "slope-0.1" / "evolution.csv").substr(0, 10), "generation");
  EXPECT_EQ(folder.load_checkpoint("slope-0.1")->generation, 1u);
  EXPECT_FALSE(folder.load_checkpoint(""));
  EXPECT_EQ(folder.checkpoint_name("slope-0.1"), (dir / "slope-0.1" / "checkpoint.json").string());
}

// timing.csv is written like every other file: a fresh run (generation 0) starts it anew, a
// resume keeps the earlier generations' rows and drops any of its own generation or later (a run
// killed between its timing row and its checkpoint), and a link under its name is replaced, its
// target untouched.
TEST(RunFolder, TimingIsRewrittenWholeNeverAppendedThroughALink) {
  const pdw_test::TestFolder scratch;
  const fs::path& dir = scratch.path();
  RunFolder folder(dir);
  folder.save_generation("", small_state(0), 0.5);
  folder.save_generation("", small_state(1), 0.25);
  folder.save_generation("", small_state(2), 0.125);
  folder.save_generation("", small_state(2), 0.75);  // generation 2 again, after a kill
  EXPECT_EQ(pdw_test::file_text(dir / "timing.csv"), "generation,wall_seconds\n0,0.5\n1,0.25\n2,0.75\n");
  folder.save_generation("", small_state(0), 1.5);  // a fresh run
  EXPECT_EQ(pdw_test::file_text(dir / "timing.csv"), "generation,wall_seconds\n0,1.5\n");
  std::ofstream(dir / "victim.txt") << "precious";
  fs::remove(dir / "timing.csv");
  fs::create_symlink(dir / "victim.txt", dir / "timing.csv");
  folder.save_generation("", small_state(1), 0.5);
  EXPECT_FALSE(fs::is_symlink(dir / "timing.csv"));
  EXPECT_EQ(pdw_test::file_text(dir / "victim.txt"), "precious");
}

// A run already in a folder is found by its checkpoints, in DIR and in phase folders, and
// clear_run removes its files (and phase folders it empties), nothing else.
TEST(RunFolder, ARunInTheFolderIsFoundAndClearedWithNothingElse) {
  const pdw_test::TestFolder scratch;
  const fs::path& dir = scratch.path();
  RunFolder folder(dir);
  EXPECT_TRUE(folder.checkpoints().empty());
  folder.save_config(evolve::paper_config());
  folder.save_generation("", small_state(1), 0.5);
  folder.save_generation("slope-0.1", small_state(1), 0.5);
  std::ofstream(dir / "notes.txt") << "mine";
  EXPECT_EQ(folder.checkpoints(), (std::vector<fs::path>{dir / "checkpoint.json", dir / "slope-0.1" / "checkpoint.json"}));
  folder.clear_run();
  EXPECT_TRUE(folder.checkpoints().empty());
  for (const char* f : {"checkpoint.json", "evolution.csv", "timing.csv", "config.json", "slope-0.1"})
    EXPECT_FALSE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
}

TEST(RunFolder, TheWinnersReportSaysHowItWasChosenAndPromotingCopiesIt) {
  const pdw_test::TestFolder scratch;
  const fs::path& dir = scratch.path();
  RunFolder folder(dir);
  evolve::Winner w;
  w.fitness = 2.5;
  w.robust = true;
  w.robustness = {true, 7, {{"nominal", 7, Outcome::walking, true}}};
  w.candidates_checked = 2;
  w.candidates_rejected = 1;
  w.curriculum_step = 3;
  auto config = evolve::paper_config();
  config.problem.theta_max = 0.6;
  folder.save_winner("slope-0.1", w, small_state(2), config);
  const WalkerFile best = load_walker_file(dir / "slope-0.1" / "best.json");
  EXPECT_EQ(best.theta_max, 0.6);
  EXPECT_EQ(best.provenance["seed"], 1);
  EXPECT_EQ(best.report["generation"], 2);
  EXPECT_EQ(best.report["fitness"], 2.5);
  EXPECT_EQ(best.report["slope_curriculum_step"], 3);
  EXPECT_FALSE(best.report.contains("reached"));
  EXPECT_FALSE(best.report.contains("refined"));
  EXPECT_EQ(best.report["robustness"]["variants"][0]["variant"], "nominal");
  EXPECT_EQ(best.report["robustness"]["required_steps"], config.robustness.required_steps);
  EXPECT_EQ(pdw_test::file_text(dir / "slope-0.1" / "population.json"), "[\n {\n  \"fitness\": 1.5,\n  \"genes\": [\n   0.5,\n   0.25\n  ]\n }\n]\n");
  folder.promote_winner("slope-0.1");
  EXPECT_EQ(pdw_test::file_text(dir / "best.json"), pdw_test::file_text(dir / "slope-0.1" / "best.json"));
}

TEST(RunFolder, CurriculumRowsAreRewrittenWhole) {
  const pdw_test::TestFolder scratch;
  const fs::path& dir = scratch.path();
  RunFolder folder(dir);
  folder.save_curriculum({{0.1, 0.6, 0.3, 0, 100, true}, {0.1974, 0.0, 0.30000001, 12, 3, false}});
  EXPECT_EQ(pdw_test::file_text(dir / "curriculum.csv"),
            "slope,push_max,theta_max,generations,best_steps,reached\n0.1,0.6,0.3,0,100,1\n0.1974,0,0.3,12,3,0\n");
}

}  // namespace
}  // namespace pdw::io
