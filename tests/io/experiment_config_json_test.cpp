// The config's JSON echo: laid out as the TOML file, and read back as the same config.
#include "io/experiment_config_json.hpp"

#include <gtest/gtest.h>

#include "evolve/experiment_fields.hpp"
#include "io/walker_file.hpp"

namespace pdw::io {
namespace {

evolve::ExperimentConfig unusual_config() {
  auto c = evolve::paper_config();
  c.seed = 77;
  c.threads = 3;
  c.problem.evolve_push = true;
  c.problem.slope_offsets = {0.0, 0.01};
  c.ga.mutation_step = ga::MutationStep::fixed;
  c.curriculum.slopes = {0.1, 0.11};
  c.curriculum.push_max = {0.3, 0.2};
  c.refine.generations = 4;
  c.goal_steps = 50;
  const std::string walker = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.1-rest.json";
  c.start_from = {{walker, load_walker_file(walker).walker}};
  return c;
}

TEST(ExperimentConfigJson, TheEchoIsLaidOutAsTheTomlFile) {
  const auto j = to_json(unusual_config());
  for (const char* section : {"walker", "sim", "ga", "stage", "curriculum", "refine", "goal", "robustness", "certify"})
    EXPECT_TRUE(j.contains(section)) << section;
  EXPECT_EQ(j.size(), evolve::config_sections().size());  // one table per section of the field table
  EXPECT_EQ(j["ga"]["seed"], 77);
  EXPECT_EQ(j["ga"]["mutation_step"], "fixed");
  EXPECT_EQ(j["stage"].size(), 3u);
  EXPECT_EQ(j["stage"][1]["name"], "two steps");
  EXPECT_EQ(j["stage"][1]["gamma"], 2.0);
  EXPECT_EQ(j["walker"]["start_from"][0], std::string(PDW_SOURCE_ROOT) + "/assets/walkers/slope0.1-rest.json");
}

TEST(ExperimentConfigJson, TheEchoReadsBackAsTheSameConfig) {
  for (const auto& c : {evolve::paper_config(), unusual_config()}) {
    const auto j = to_json(c);
    const auto back = experiment_config_from_json(nlohmann::json::parse(j.dump(2)), "config.json", "/elsewhere");
    EXPECT_EQ(to_json(back), j);
    EXPECT_EQ(back.seed, c.seed);
    EXPECT_EQ(back.ga.stages.size(), c.ga.stages.size());
  }
}

TEST(ExperimentConfigJson, BadValuesAreNamedAsInTomlFiles) {
  auto j = to_json(evolve::paper_config());
  j["robustness"]["candidates"] = -1;
  try {
    experiment_config_from_json(j, "config.json", ".");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "config 'config.json': key 'robustness.candidates' = -1: expected a whole number in [1, 1000]");
  }
}

}  // namespace
}  // namespace pdw::io
