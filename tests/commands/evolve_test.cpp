// commands::evolve: the config read and the flags' fields put over it, the run in its folder, its
// progress, and fields refused naming the flag.
#include "commands/evolve.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "commands_test_support.hpp"
#include "io/folder_lock.hpp"
#include "shared/file_text.hpp"
#include "io/walker_file.hpp"
#include "shared/locked_folder.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::EvolveRequest;
using pdw::commands::evolve;

TEST(EvolveCommand, TheFieldsGoOverTheConfigAndTheRunFillsItsFolder) {
  const pdw_test::TestFolder dir("pdw-commands-evolve");
  EvolveRequest r;
  r.config = pdw_test::tiny_toml;
  r.fields = {{"ga.seed", "--seed", "5"}, {"ga.threads", "--threads", "1"}};
  r.out = dir / "run";
  int generations = 0, phases = 0;
  pdw::commands::EvolveProgress progress{[&](const pdw::evolve::GenerationProgress&) { ++generations; },
                                         [&](const std::string&) { ++phases; },
                                         {}};
  const auto e = evolve(r, progress);
  EXPECT_EQ(e.config.seed, 5u);
  EXPECT_EQ(e.config.threads, 1u);
  EXPECT_EQ(e.config.ga.population, 4u);  // tiny.toml's
  EXPECT_EQ(e.best, dir / "run" / "best.json");
  for (const char* f : {"best.json", "evolution.csv", "config.json", "checkpoint.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "run" / f)) << f;
  EXPECT_EQ(pdw::io::walker_to_json(pdw::io::load_walker_file(e.best).walker), pdw::io::walker_to_json(e.outcome.walker));
  EXPECT_GE(generations, 1);
  EXPECT_EQ(phases, 1);
  const std::string line = e.verdict_line();
  EXPECT_EQ(line.rfind("best walker " + e.best.string() + " walks " + std::to_string(e.outcome.best_steps) + " steps (", 0), 0u)
      << line;
  EXPECT_NE(line.find(e.outcome.robust ? "(passed the robustness check" : "(did NOT pass"), std::string::npos) << line;
}

TEST(EvolveCommand, AFieldItsKeyDoesNotAcceptIsRefusedNamingTheFlag) {
  const pdw_test::TestFolder dir("pdw-commands-evolve-bad");
  EvolveRequest r;
  r.config = pdw_test::tiny_toml;
  r.out = dir / "run";
  r.fields = {{"ga.population", "--population", "0"}};
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { evolve(r); }, "--population = 0: expected a whole number in [2, 100000]"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "evolution.csv"));
}

// A fresh run into a folder that holds one is refused, naming its checkpoint, and leaves it as it
// was; with force it replaces it (nothing of the old run left), and resume and force together
// are a bad request.
TEST(EvolveCommand, AFreshRunOnAFolderHoldingACheckpointIsRefusedUnlessForced) {
  const pdw_test::TestFolder dir("pdw-commands-evolve-again");
  EvolveRequest r;
  r.config = pdw_test::tiny_toml;
  r.fields = {{"ga.threads", "--threads", "1"}, {"ga.generations", "--generations", "2"}};
  r.out = dir / "run";
  evolve(r);
  const std::string checkpoint = pdw_test::file_text(dir / "run" / "checkpoint.json");
  std::filesystem::create_directories(dir / "run" / "slope-0.2");
  std::ofstream(dir / "run" / "slope-0.2" / "checkpoint.json") << "{}";
  r.fields.push_back({"ga.seed", "--seed", "9"});
  try {
    evolve(r);
    FAIL() << "no error";
  } catch (const pdw::commands::RunInFolder& e) {
    EXPECT_EQ(std::string(e.what()), "'" + (dir / "run").string() + "' holds an evolution run (" +
                                         (dir / "run" / "checkpoint.json").string() +
                                         "): a fresh run would overwrite it; resume it, or replace it");
    EXPECT_EQ(e.kind, pdw::commands::Failure::Kind::bad_request);
  }
  EXPECT_EQ(pdw_test::file_text(dir / "run" / "checkpoint.json"), checkpoint);
  r.force = true;
  r.resume = true;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { evolve(r); }, "resume and force"));
  r.resume = false;
  const auto e = evolve(r);
  EXPECT_EQ(e.config.seed, 9u);
  EXPECT_NE(pdw_test::file_text(dir / "run" / "checkpoint.json"), checkpoint);
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "slope-0.2"));  // the old run's phase, gone
}

// Another process writing the folder: refused by its pid, nothing written.
TEST(EvolveCommand, AFolderAnotherProcessHoldsIsRefusedNamingItsPid) {
  const pdw_test::TestFolder dir("pdw-commands-evolve-locked");
  const pdw_test::LockedFolder held(dir / "run");
  EvolveRequest r;
  r.config = pdw_test::tiny_toml;
  r.out = dir / "run";
  try {
    evolve(r);
    ADD_FAILURE() << "no error";
  } catch (const pdw::io::FolderInUse& e) {
    EXPECT_EQ(std::string(e.what()).rfind("'" + (dir / "run").string() + "' is in use by pid " + std::to_string(held.pid()), 0), 0u)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "evolution.csv"));
}

// Only a gene walker can be evolved: a start walker of another model is refused naming the flag,
// the file, its model and what can be evolved, before the run starts.
TEST(EvolveCommand, AStartWalkerOfAnotherModelIsRefusedSayingWhatCanBeEvolved) {
  const pdw_test::TestFolder dir("pdw-commands-evolve-model");
  EvolveRequest r;
  r.config = pdw_test::tiny_toml;
  r.out = dir / "run";
  r.start_from = {pdw_test::walkers + "rimless-wheel.json"};
  EXPECT_TRUE(pdw_test::IsBadRequest(
      [&] { evolve(r); }, "pdw evolve: start_from " + pdw_test::walkers + "rimless-wheel.json: walker file '" +
                              pdw_test::walkers + "rimless-wheel.json': is a rimless_wheel walker ('model' is \"rimless_wheel\"), "
                              "not a gene walker ('genes': the ODE walker's 11 genes): only a gene walker (model \"ode_walker\", "
                              "the paper's 11 genes) can be evolved, not a rimless_wheel walker"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "evolution.csv"));
}

}  // namespace
