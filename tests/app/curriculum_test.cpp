// pdw evolve end to end: the slope curriculum with per-step bounds, runs seeded from walker files, and
// the paper's final step (refine) never losing the GA's best.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "io/walker_file.hpp"

namespace fs = std::filesystem;

namespace {

const std::string root = PDW_SOURCE_ROOT;

// A config in `dir` that starts from the shipped slope-0.05 walker; `extra` is appended.
fs::path write_config(const fs::path& dir, const std::string& extra, const std::string& theta_max = "0.6",
                      const std::string& second_dt = "0.005") {
  fs::create_directories(dir);
  const fs::path p = dir / "config.toml";
  std::ofstream(p) << "[walker]\nslope = 0.05\nevolve_push = true\ntheta_max = " << theta_max << "\nstart_from = \"" << root
                   << "/assets/walkers/slope0.05-push.json\"\n[sim]\ndt = 0.005\n[ga]\npopulation = 4\nseed = 2\n"
                   << "[[stage]]\nmax_time = 20.0\n[robustness]\nrequired_steps = 2\nsecond_dt = " << second_dt << "\ncandidates = 1\n"
                   << extra;
  return p;
}

nlohmann::json checkpoint(const fs::path& dir) { return nlohmann::json::parse(pdw_test::read(dir / "checkpoint.json")); }

TEST(PdwEvolveCurriculum, LowersThePushBoundAndStartsFromTheWalkerFile) {
  const fs::path dir = fs::temp_directory_path() / "pdw_curriculum_push";
  fs::remove_all(dir);
  const auto config = write_config(dir, "[curriculum]\nslopes = [0.05, 0.05]\npush_max = [0.6, 0.0]\n"
                                        "generations_per_slope = 1\nadvance_steps = 2\nadvance_robust = true\n");
  const auto r = pdw_test::pdw("evolve --threads 2 --config " + config.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;

  const std::string csv = pdw_test::read(dir / "out" / "curriculum.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "slope,push_max,theta_max,generations,best_steps,reached");
  EXPECT_NE(csv.find("\n0.05,0.6,0.6,0,"), std::string::npos) << csv;  // the seed walker walks: no generation needed
  EXPECT_NE(csv.find("\n0.05,0,0.6,"), std::string::npos) << csv;

  // Generation 0 of the first step: individual 0 is the walker file's genome, bit for bit.
  const auto seed = pdw::io::load_walker_file(root + "/assets/walkers/slope0.05-push.json").walker;
  const auto genes = pdw::to_array(seed.genes);
  const auto first = checkpoint(dir / "out" / "slope-0.05-push-0.6")["population"][0]["genes"].get<std::vector<double>>();
  ASSERT_EQ(first.size(), 12u);
  for (std::size_t i = 0; i < genes.size(); ++i) EXPECT_EQ(first[i], genes[i]) << i;
  EXPECT_EQ(first[11], seed.options.initial_push);

  // The run's best.json is the steepest reached step's.
  EXPECT_EQ(pdw_test::read(dir / "out" / "best.json"), pdw_test::read(dir / "out" / "slope-0.05-push-0.6" / "best.json"));

  // The second step's bound is 0: every carried-over genome had its push clamped to 0.
  for (const auto& ind : checkpoint(dir / "out" / "slope-0.05-push-0")["population"])
    EXPECT_EQ(ind["genes"][11].get<double>(), 0.0);
  fs::remove_all(dir);
}

TEST(PdwEvolveCurriculum, WithAdvanceRobustAWalkerThatOnlyWalksAtItsOwnDtDoesNotAdvance) {
  const fs::path dir = fs::temp_directory_path() / "pdw_curriculum_not_robust";
  fs::remove_all(dir);
  // At dt 0.1 no walker takes 2 steps, so the robustness check fails every candidate.
  const auto config = write_config(dir, "[curriculum]\nslopes = [0.05, 0.06]\ngenerations_per_slope = 2\n"
                                        "advance_steps = 2\nadvance_robust = true\n", "0.6", "0.1");
  const auto r = pdw_test::pdw("evolve --threads 2 --config " + config.string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("no walker passed the robustness check with 2 steps at the first slope 0.05"), std::string::npos)
      << r.output;
  const std::string csv = pdw_test::read(dir / "out" / "curriculum.csv");  // one row: all generations used, not reached
  EXPECT_EQ(csv.rfind("slope,push_max,theta_max,generations,best_steps,reached\n0.05,0.6,0.6,2,", 0), 0u) << csv;
  EXPECT_TRUE(csv.ends_with(",0\n") && std::count(csv.begin(), csv.end(), '\n') == 2) << csv;
  // The stalled step still leaves its best walker, marked as not reached, and the error names it.
  const fs::path stalled = dir / "out" / "slope-0.05" / "best.json";
  EXPECT_NE(r.output.find("(its best walker: " + stalled.string() + ")"), std::string::npos) << r.output;
  const auto report = nlohmann::json::parse(pdw_test::read(stalled))["report"];
  EXPECT_EQ(report["reached"], false);
  EXPECT_EQ(report["robust"], false);
  fs::remove_all(dir);
}

TEST(PdwEvolveCurriculum, SeveralStartWalkersTakeTurns) {
  const fs::path dir = fs::temp_directory_path() / "pdw_start_from_two";
  fs::remove_all(dir);
  const auto config = write_config(dir, "");
  const std::string a = root + "/assets/walkers/slope0.05-push.json", b = root + "/assets/walkers/slope0.1-push.json";
  const auto r = pdw_test::pdw("evolve --generations 0 --config " + config.string() + " --out " + (dir / "out").string() +
                               " --start-from " + a + " " + b);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto population = checkpoint(dir / "out")["population"];
  ASSERT_EQ(population.size(), 4u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto w = pdw::io::load_walker_file(i == 0 ? a : b).walker;
    const auto genes = population[i]["genes"].get<std::vector<double>>();
    const auto expected = pdw::to_array(w.genes);
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), genes.begin())) << i;
    EXPECT_EQ(genes[11], w.options.initial_push) << i;
  }
  const auto echoed = nlohmann::json::parse(pdw_test::read(dir / "out" / "config.json"))["walker"]["start_from"];
  EXPECT_EQ(echoed, nlohmann::json({a, b}));
  fs::remove_all(dir);
}

TEST(PdwEvolveCurriculum, AStartWalkerAboveTheFirstStepsLoweredBoundIsClampedOntoIt) {
  const fs::path dir = fs::temp_directory_path() / "pdw_curriculum_clamped_start";
  fs::remove_all(dir);
  // The seed walker's θ is 0.6, the run's range; the first step allows 0.59 (a continuation restarted
  // where one stopped): the walker starts at 0.59 instead of being refused.
  const auto config = write_config(dir, "[curriculum]\nslopes = [0.05]\ntheta_max = [0.59]\n"
                                        "generations_per_slope = 1\nadvance_steps = 1\n");
  const auto r = pdw_test::pdw("evolve --config " + config.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto seed = pdw::io::load_walker_file(root + "/assets/walkers/slope0.05-push.json").walker;
  ASSERT_GT(seed.genes.theta, 0.59);
  auto expected = pdw::to_array(seed.genes);
  const auto first = checkpoint(dir / "out" / "slope-0.05-theta-0.59")["population"][0]["genes"].get<std::vector<double>>();
  ASSERT_EQ(first.size(), 12u);
  expected[10] = 0.59;  // θ is the last of section 5.1's genes
  ASSERT_EQ(std::string(pdw::gene_table[10].name), "theta");
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(first[i], expected[i]) << i;
  EXPECT_EQ(first[11], seed.options.initial_push);
  fs::remove_all(dir);
}

TEST(PdwEvolveCurriculum, AStartWalkerOutsideTheRangesIsAnErrorNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "pdw_curriculum_bad_start";
  fs::remove_all(dir);
  auto config = write_config(dir, "", "0.5");
  const auto r = pdw_test::pdw("evolve --config " + config.string() + " --out " + (dir / "out").string() + " --start-from " +
                               root + "/assets/walkers/evolved-curriculum-slope0.21.json --generations 1");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("evolved-curriculum-slope0.21.json': theta = 0.54"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outside this run's range [0, 0.5]"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(PdwEvolveRefine, ARefinedWalkerThatIsNotRobustDoesNotReplaceTheGasBest) {
  const fs::path dir = fs::temp_directory_path() / "pdw_refine_not_robust";
  fs::remove_all(dir);
  // At second_dt 0.1 no walker takes 2 steps, so neither the GA's best nor the refined one is robust.
  const auto config = write_config(dir, "[refine]\ngenerations = 2\nmax_time = 20.0\n", "0.6", "0.1");
  const auto r = pdw_test::pdw("evolve --generations 0 --config " + config.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "out" / "refine" / "checkpoint.json"));
  const auto report = nlohmann::json::parse(pdw_test::read(dir / "out" / "best.json"))["report"];
  EXPECT_EQ(report["refined"]["robust"], false);
  // best.json is the GA's winner: equation 2's fitness (the walker moves forward), not the
  // refinement's −⟨ΔZ⟩, which is never positive.
  const auto best = checkpoint(dir / "out")["best_per_stage"].back()["individual"]["fitness"].get<double>();
  EXPECT_GT(report["fitness"].get<double>(), 0.0);
  EXPECT_EQ(report["fitness"].get<double>(), best);
  fs::remove_all(dir);
}

TEST(PdwEvolveCurriculum, BoundListsMustMatchTheSlopes) {
  const fs::path dir = fs::temp_directory_path() / "pdw_curriculum_bad_lists";
  fs::remove_all(dir);
  auto r = pdw_test::pdw("evolve --out /tmp/pdw_unused --config " +
                         write_config(dir, "[curriculum]\nslopes = [0.05, 0.1]\ntheta_max = [0.4]\n").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("curriculum.theta_max' has 1 entries, expected one per slope (2)"), std::string::npos) << r.output;
  r = pdw_test::pdw("evolve --out /tmp/pdw_unused --config " +
                    write_config(dir, "[curriculum]\nslopes = [0.05]\npush_max = [0.7]\n").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("curriculum.push_max' holds 0.7, outside [0, 0.6]"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
