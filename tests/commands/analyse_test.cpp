// commands::analyse: the walk it chooses, the gait it returns and writes, and the requests it refuses.
#include "commands/analyse.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "io/walker_file.hpp"
#include "shared/file_text.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::AnalyseRequest;
using pdw::commands::analyse;
using pdw_test::IsBadRequest;

AnalyseRequest simplest(double slope) {
  AnalyseRequest r;
  r.model = "simplest";
  r.slope = slope;
  return r;
}

TEST(AnalyseCommand, TheSimplestModelsLongGaitIsPeriodOneAndStableAndWrittenAsReturned) {
  const pdw_test::TestFolder dir("pdw-commands-analyse");
  AnalyseRequest r = simplest(0.009);
  r.out = dir.path();
  const auto a = analyse(r);
  EXPECT_EQ(a.report.period, 1);
  EXPECT_TRUE(a.verdict.periodic_and_stable()) << a.verdict.explanation();
  EXPECT_DOUBLE_EQ(a.gait.at("source").at("slope").get<double>(), 0.009);
  EXPECT_EQ(a.gait.at("source").at("model"), "simplest");
  ASSERT_EQ(a.written, (std::vector<std::filesystem::path>{dir / "gait.json", dir / "return_map.csv"}));
  EXPECT_EQ(nlohmann::json::parse(pdw_test::file_text(dir / "gait.json")), a.gait);
  EXPECT_TRUE(std::filesystem::exists(dir / "return_map.csv"));
  EXPECT_TRUE(a.roughness_table.empty());
}

TEST(AnalyseCommand, WithoutAFolderNothingIsWritten) {
  const auto a = analyse(simplest(0.009));
  EXPECT_TRUE(a.written.empty());
  EXPECT_EQ(a.gait.at("period"), 1);
}

TEST(AnalyseCommand, TheShortGaitAndAChaoticSlopeAreNotPeriodicAndStable) {
  AnalyseRequest r = simplest(0.009);
  r.gait = "short";
  EXPECT_FALSE(analyse(r).verdict.periodic_and_stable());
  EXPECT_FALSE(analyse(simplest(0.0185)).verdict.periodic_and_stable());
}

TEST(AnalyseCommand, RoughnessGivesItsTableAndGoesIntoTheGait) {
  AnalyseRequest r = simplest(0.009);
  r.roughness = true;
  const auto a = analyse(r);
  EXPECT_NE(a.roughness_table.find("roughness of the stride map"), std::string::npos) << a.roughness_table;
  ASSERT_TRUE(a.gait.at("roughness").is_object());
  EXPECT_EQ(a.gait.at("roughness").at("quotient").at(0).size(), 4u);  // the simplest walker's 4 coordinates
}

TEST(AnalyseCommand, AWalkerFileIsTheOdeWalkerUnlessKneedIsAsked) {
  AnalyseRequest r;
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  r.steps = 20;
  const auto ode = analyse(r);
  EXPECT_EQ(ode.gait.at("source").at("model"), "ode_walker");
  EXPECT_EQ(ode.gait.at("source").at("walker_file"), r.walker.file);
  EXPECT_TRUE(ode.gait.at("source").contains("coordinates_because"));
  r.model = "kneed";
  const auto kneed = analyse(r);
  EXPECT_EQ(kneed.gait.at("source").at("model"), "kneed");
  EXPECT_FALSE(kneed.gait.at("source").contains("coordinates_because"));
}

// The case: slope0.1-push at difference step 0.01 read max |λ| 0.974 and "stable"; the
// Jacobian at 0.0025 gives 0.488 (as the default step does), so the multipliers are unreliable.
TEST(AnalyseCommand, ADifferenceStepPastTheLinearRangeGivesUnreliableMultipliersAndNoVerdict) {
  AnalyseRequest r;
  r.walker.file = pdw_test::walkers + "slope0.1-push.json";
  r.steps = 60;
  r.overrides.fd_step = 0.01;
  const auto a = analyse(r);
  EXPECT_EQ(a.gait.at("period"), 1);
  EXPECT_EQ(a.gait.at("multipliers_reliable"), false);
  EXPECT_NEAR(a.gait.at("jacobian_check").at("max_modulus").get<double>(), 0.974, 0.001);
  EXPECT_NEAR(a.gait.at("jacobian_check").at("check_max_modulus").get<double>(), 0.488, 0.001);
  EXPECT_TRUE(a.gait.at("max_floquet_modulus").is_null());
  EXPECT_FALSE(a.verdict.periodic_and_stable());
  EXPECT_NE(a.verdict.explanation().find("multipliers unreliable, no stability verdict"), std::string::npos)
      << a.verdict.explanation();
}

TEST(AnalyseCommand, EachFileIsAnalysedByItsOwnModelWithoutAFlag) {
  AnalyseRequest r;
  r.steps = 60;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  const auto compass = analyse(r);
  EXPECT_EQ(compass.model, "mechanism");
  EXPECT_EQ(compass.gait.at("source").at("model"), "kneed");
  r.walker.file = pdw_test::walkers + "rimless-wheel.json";
  const auto wheel = analyse(r);
  EXPECT_EQ(wheel.model, "rimless_wheel");
  EXPECT_EQ(wheel.gait.at("source").at("model"), "rimless_wheel");
  EXPECT_EQ(wheel.gait.at("period"), 1);
  EXPECT_EQ(wheel.gait.at("newton").at("jacobian"), "exact");
  // cos² 2α with α = π/8: ½ (tests/models checks it, and ω*, to 1e-9 against the closed forms).
  EXPECT_NEAR(wheel.gait.at("floquet_multipliers").at(0).at(0).get<double>(), 0.5, 1e-9);
}

TEST(AnalyseCommand, RefusesARequestThatNamesNoOneWalk) {
  AnalyseRequest r = simplest(0.009);
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  EXPECT_TRUE(IsBadRequest([&] { analyse(r); }, "model simplest takes no WALKER.json"));
  // A named request, not AnalyseRequest{} in the lambda: g++ 12 -O3 warns that temporary's string
  // "may be used uninitialized" (a false -Wmaybe-uninitialized, which CI's -Werror would fail on).
  const AnalyseRequest nothing;
  EXPECT_TRUE(IsBadRequest([&] { analyse(nothing); }, "give a WALKER.json or model simplest (got model '')"));
  EXPECT_TRUE(IsBadRequest([] { analyse(simplest(0.0)); }, "slope = 0.0: expected 0 < G < 0.1 (rad)"));
  EXPECT_TRUE(IsBadRequest([] { analyse(simplest(0.1)); }, "slope = 0.1: expected 0 < G < 0.1"));
  AnalyseRequest missing;
  missing.walker.file = "/nonexistent/walker.json";
  EXPECT_THROW(analyse(missing), pdw::io::WalkerFileError);  // the reader's error, unchanged
}

}  // namespace
