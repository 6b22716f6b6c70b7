// commands::evolve: the config read and the flags' fields put over it, the run in its folder, its
// progress, and fields refused naming the flag.
#include "commands/evolve.hpp"

#include <gtest/gtest.h>

#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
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
                                         [&](const std::string&) { ++phases; }};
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

}  // namespace
