// The experiment config read from TOML: the paper's defaults where keys are left out, start walkers
// read relative to the config file, and bad input named by key, value and what was expected.
#include "io/experiment_config_toml.hpp"

#include <gtest/gtest.h>

#include "io/experiment_config_json.hpp"

namespace pdw::io {
namespace {

std::string toml_error_of(const std::string& toml) {
  try {
    parse_experiment_config(toml, "test.toml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ExperimentConfigToml, AnEmptyFileIsThePapersConfig) {
  EXPECT_EQ(to_json(parse_experiment_config("", "empty.toml")), to_json(evolve::paper_config()));
}

TEST(ExperimentConfigToml, TheShippedPaperTomlIsThePapersConfig) {
  EXPECT_EQ(to_json(load_experiment_config(std::string(PDW_SOURCE_ROOT) + "/assets/configs/paper.toml")),
            to_json(evolve::paper_config()));
}

TEST(ExperimentConfigToml, BadValuesNameTheKeyTheValueAndWhatWasExpected) {
  EXPECT_EQ(toml_error_of("[ga]\npopulation = -3\n"),
            "config 'test.toml': key 'ga.population' = -3: expected a whole number in [2, 100000]");
  EXPECT_EQ(toml_error_of("[ga]\npopulation = 3.0\n"),
            "config 'test.toml': key 'ga.population' = 3.0: expected a whole number in [2, 100000]");
  EXPECT_EQ(toml_error_of("[ga]\npopulaton = 3\n").rfind("config 'test.toml': key 'ga.populaton' is unknown (expected one of: population, ", 0), 0u);
  EXPECT_EQ(toml_error_of("[gaa]\n").rfind("config 'test.toml': key 'gaa' is unknown (expected one of: walker, sim, ga, ", 0), 0u);
  EXPECT_EQ(toml_error_of("[sim]\ndt = \"fast\"\n"),
            "config 'test.toml': key 'sim.dt' = \"fast\": expected a number in [1e-06, 0.1] (time units)");
  EXPECT_EQ(toml_error_of("[sim]\ndt = nan\n"), "config 'test.toml': key 'sim.dt' = nan: expected a number in [1e-06, 0.1] (time units)");
  EXPECT_EQ(toml_error_of("[ga]\nmutation_scale = \"size\"\n"),
            "config 'test.toml': key 'ga.mutation_scale' = \"size\": expected one of: range, value");
  EXPECT_EQ(toml_error_of("[[stage]]\nmax_time = 0\n"),
            "config 'test.toml': key 'stage[0].max_time' and max_steps are both 0: evaluations would never end");
  EXPECT_EQ(toml_error_of("[[stage]]\nmax_time = 5\n[[stage]]\nalfa = 1\n").rfind("config 'test.toml': key 'stage[1].alfa' is unknown", 0), 0u);
}

// TOML itself forbids a key or a table given twice (the last one must not win silently), and the
// reader nests at most 256 values deep: a config a million brackets deep is refused, not a crash.
TEST(ExperimentConfigToml, AKeyOrTableGivenTwiceAndDeepNestingAreRefused) {
  EXPECT_EQ(toml_error_of("[ga]\npopulation = 4\npopulation = 6\n"),
            "config 'test.toml': not valid TOML at line 3: Error while parsing key-value pair: cannot redefine existing "
            "integer 'population'");
  EXPECT_EQ(toml_error_of("[ga]\npopulation = 4\n[ga]\nseed = 3\n"),
            "config 'test.toml': not valid TOML at line 3: Error while parsing table header: cannot redefine existing table 'ga'");
  EXPECT_NE(toml_error_of("a = " + std::string(1000000, '[') + std::string(1000000, ']') + "\n").find("exceeded maximum nested value depth"),
            std::string::npos);
}

TEST(ExperimentConfigToml, CurriculumBoundListsMustMatchTheSlopes) {
  EXPECT_EQ(toml_error_of("[curriculum]\nslopes = [0.05, 0.1]\ntheta_max = [0.4]\n"),
            "config 'test.toml': key 'curriculum.theta_max' has 1 entries, expected one per slope (2)");
  EXPECT_EQ(toml_error_of("[walker]\nevolve_push = true\n[curriculum]\nslopes = [0.05]\npush_max = [0.7]\n"),
            "config 'test.toml': key 'curriculum.push_max' = [0.7]: expected an array of numbers in [0, 0.6] (rad/s)");
  EXPECT_EQ(toml_error_of("[curriculum]\nslopes = [0.05]\npush_max = [0.5]\n"),
            "config 'test.toml': key 'curriculum.push_max' needs walker.evolve_push = true (it bounds the evolved push)");
}

// The stability score's multipliers are the exact model's: its winner must be certified in ODE.
TEST(ExperimentConfigToml, TheStabilityFitnessNeedsCertifiedWinners) {
  EXPECT_EQ(toml_error_of("[walker]\nfitness = \"stability\"\n"),
            "config 'test.toml': key 'walker.fitness' = \"stability\" needs certify.required = true: the score's "
            "multipliers are the exact model's, and a winner counts only once the ODE walker's agree (docs/evolve.md)");
  EXPECT_EQ(toml_error_of("[walker]\nfitness = \"stability\"\n[certify]\nrequired = true\n"), "(no error)");
}

TEST(ExperimentConfigToml, AStageLeftOutKeepsEveryStageDefault) {
  const auto c = parse_experiment_config("[[stage]]\nmax_steps = 100\n[[stage]]\nname = \"long\"\ngamma = 4.0\n", "t.toml");
  ASSERT_EQ(c.ga.stages.size(), 2u);
  EXPECT_EQ(c.ga.stages[0].name, "stage 1");
  EXPECT_EQ(c.ga.stages[1].name, "long");
  EXPECT_EQ(c.ga.stages[1].parameter, 1);
  EXPECT_EQ(c.problem.stages[0].max_steps, 100);
  EXPECT_EQ(c.problem.stages[0].max_time, 60.0);
  EXPECT_EQ(c.problem.stages[1].weights.gamma, 4.0);
  EXPECT_EQ(c.problem.stages[1].weights.alpha, 1.0);
}

TEST(ExperimentConfigToml, StartWalkersAreReadRelativeToTheConfigFile) {
  const auto c = parse_experiment_config("[walker]\nstart_from = [\"../walkers/slope0.1-rest.json\"]\n",
                                         std::string(PDW_SOURCE_ROOT) + "/assets/configs/x.toml");
  ASSERT_EQ(c.start_from.size(), 1u);
  EXPECT_EQ(c.start_from[0].path, std::filesystem::path(PDW_SOURCE_ROOT) / "assets/walkers/slope0.1-rest.json");
  EXPECT_EQ(c.start_from[0].walker.slope, 0.1);
  EXPECT_EQ(to_json(c)["walker"]["start_from"], nlohmann::json({c.start_from[0].path.string()}));
  EXPECT_NE(toml_error_of("[walker]\nstart_from = \"missing.json\"\n").find("missing.json': cannot be opened"),
            std::string::npos);
}

// walker.start_from names walkers to evolve: a file of another model is refused naming the key,
// the value, the model and what can be evolved.
TEST(ExperimentConfigToml, AStartWalkerOfAnotherModelSaysWhatCanBeEvolved) {
  const std::string root = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/";
  const std::string e = toml_error_of("[walker]\nstart_from = [\"" + root + "compass-gait.json\"]\n");
  EXPECT_NE(e.find("key 'walker.start_from' = \"" + root + "compass-gait.json\": walker file"), std::string::npos) << e;
  EXPECT_NE(e.find("only a gene walker (model \"ode_walker\", the paper's 11 genes) can be evolved, not a mechanism walker"),
            std::string::npos) << e;
}

}  // namespace
}  // namespace pdw::io
