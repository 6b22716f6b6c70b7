// The pdw command as users meet it: bad input exits non-zero with a message naming the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "app_test_support.hpp"

namespace {

using pdw_test::CommandRun;
using pdw_test::pdw;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = pdw_test::scratch(name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(Cli, SimulateReportsABadWalkerFileAndExitsNonZero) {
  const CommandRun r = pdw("simulate " + write_temp("pdw_bad_walker.json", "{\"genes\": {}}"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("missing key 'genes.sphere_radius'"), std::string::npos) << r.output;
}

TEST(Cli, SimulatePrintsASummaryOfTheShippedWalker) {
  const CommandRun r = pdw("simulate " + std::string(PDW_SOURCE_ROOT) + "/assets/walkers/counterexamples/paper-table1.json --seconds 20");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"outcome\": \"fell\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"steps\": 2"), std::string::npos) << r.output;
}

// Asked for N steps, simulate walks N steps: the default 60 time units (13 steps of this walker)
// apply only without --steps, or when --seconds asks for them.
TEST(Cli, SimulateWalksTheStepsAskedFor) {
  const std::string walker = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.05-push.json";
  CommandRun r = pdw("simulate " + walker + " --steps 15");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"outcome\": \"walking\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"steps\": 15,"), std::string::npos) << r.output;
  r = pdw("simulate " + walker + " --steps 15 --seconds 60");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("\"steps\": 15,"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time limit"), std::string::npos) << r.output;
}

TEST(Cli, EvolveReportsABadConfigAndExitsNonZero) {
  const CommandRun r = pdw("evolve --out " + pdw_test::scratch("unused").string() + " --config " + write_temp("pdw_bad_config.toml", "[ga]\npopulation = -3\n"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("key 'ga.population' = -3: expected a whole number in [2, 100000]"), std::string::npos) << r.output;
}

TEST(Cli, AFlagThatSetsAConfigFieldIsCheckedAsTheConfigKeyIs) {
  CommandRun r = pdw("evolve --out " + pdw_test::scratch("unused").string() + " --population 0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--population = 0: expected a whole number in [2, 100000]"), std::string::npos) << r.output;
  r = pdw("evolve --out " + pdw_test::scratch("unused").string() + " --generations 1.5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--generations = 1.5: expected a whole number in [0, 10000000]"), std::string::npos) << r.output;
}

TEST(Cli, AnEvolutionRepeatsItselfFromItsOwnConfigJson) {
  const auto dir = pdw_test::scratch("pdw_cli_config_json");
  std::filesystem::remove_all(dir);
  const std::string tiny = std::string(PDW_SOURCE_ROOT) + "/tests/app/tiny.toml";
  ASSERT_EQ(pdw("evolve --config " + tiny + " --out " + (dir / "a").string()).code, 0);
  const CommandRun r = pdw("evolve --config " + (dir / "a" / "config.json").string() + " --out " + (dir / "b").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"evolution.csv", "best.json", "config.json", "population.json"})
    EXPECT_EQ(pdw_test::read(dir / "a" / f), pdw_test::read(dir / "b" / f)) << f;
  std::filesystem::remove_all(dir);
}

TEST(Cli, UnknownSubcommandAndHelp) {
  EXPECT_NE(pdw("fly").code, 0);
  const CommandRun help = pdw("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("simulate"), std::string::npos);
}

}  // namespace
