// gait.json and return_map.csv as `pdw analyse` writes them.
#include "io/gait_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/simplest_walker.hpp"
#include "drifting_walk.hpp"
#include "shared/test_folder.hpp"

namespace pdw::io {
namespace {

using nlohmann::json;

analysis::GaitAnalysis simplest_report() {
  const analysis::SimplestWalker model{.slope = 0.009};
  const auto map = analysis::simplest_walker_stride_map(model);
  Eigen::VectorXd start = analysis::simplest_walker_long_gait_guess(0.009);
  start = analysis::simplest_walker_section(start(0), start(1) * 1.001);
  return analysis::analyse_gait(analysis::simulate_simplest_walker(model, start, 50), &map, {});
}

TEST(GaitAnalysis, GaitJsonHasTheIssuesKeysWithTheirTypes) {
  const auto r = simplest_report();
  const json j = json::parse(gait_json(r, {{"model", "simplest"}}).dump());  // survives a round trip
  EXPECT_EQ(j.at("outcome"), "periodic");
  EXPECT_EQ(j.at("steps"), 50);
  EXPECT_EQ(j.at("step_periods").size(), 50u);
  EXPECT_EQ(j.at("step_lengths").size(), 50u);
  EXPECT_EQ(j.at("section_coordinates"), json({"theta", "theta_dot", "phi", "phi_dot"}));
  EXPECT_EQ(j.at("sections").size(), 51u);
  EXPECT_EQ(j.at("sections")[0].size(), 4u);
  EXPECT_EQ(j.at("period"), 1);
  EXPECT_EQ(j.at("transient_steps"), r.transient_steps);
  EXPECT_EQ(j.at("periodic"), true);
  EXPECT_NEAR(j.at("fixed_point")[0].get<double>(), 0.20031090049483, 1e-9);
  ASSERT_EQ(j.at("floquet_multipliers").size(), 4u);
  EXPECT_EQ(j.at("floquet_multipliers")[0].size(), 2u);  // [re, im]
  EXPECT_NEAR(std::hypot(j["floquet_multipliers"][0][0].get<double>(), j["floquet_multipliers"][0][1].get<double>()),
              j.at("max_floquet_modulus").get<double>(), 1e-12);
  EXPECT_EQ(j.at("floquet_multiplier_pinned"), json({false, false, true, true}));
  EXPECT_EQ(j.at("stable"), true);
  EXPECT_NEAR(j.at("cost_of_transport").get<double>(), std::sin(0.009), 1e-7);
  EXPECT_GT(j.at("speed").get<double>(), 0.1);
  EXPECT_EQ(j.at("analysis_settings").at("max_period"), 16);
  EXPECT_EQ(j.at("source").at("model"), "simplest");
  EXPECT_EQ(j.at("verdict").at("periodic_and_stable"), true);
  // The difference Jacobian, checked at a quarter of its step.
  EXPECT_EQ(j.at("multipliers_reliable"), true);
  EXPECT_EQ(j.at("jacobian_check").at("finite_difference_step"), 1e-6);
  EXPECT_EQ(j.at("jacobian_check").at("check_step"), 2.5e-7);
  EXPECT_LT(j.at("jacobian_check").at("multiplier_difference").get<double>(), 1e-6);
  EXPECT_EQ(j.at("jacobian_check").at("reliable"), true);
}

// P(x) = 0.9 x + 20 x^3 differenced at h = 0.1 reads 1.1, at h / 4 0.9125: gait.json says the
// multipliers are unreliable and claims no stability (max_floquet_modulus null).
TEST(GaitAnalysis, UnreliableMultipliersAreMarkedAndNoStabilityIsClaimed) {
  const analysis::StrideMap cubic = [](const Eigen::VectorXd& x) {
    analysis::StrideOutcome o;
    o.ok = true;
    o.next = Eigen::VectorXd::Constant(1, 0.9 * x(0) + 20.0 * x(0) * x(0) * x(0));
    o.period = 1.0;
    return o;
  };
  analysis::AnalysisSettings settings;
  settings.finite_difference_step = 0.1;
  const auto series = analysis::iterate_stride_map(cubic, Eigen::VectorXd::Constant(1, 1e-3), 300, {"x"});
  const json j = gait_json(analysis::analyse_gait(series, &cubic, settings), nullptr);
  EXPECT_EQ(j.at("multipliers_reliable"), false);
  EXPECT_EQ(j.at("jacobian_check").at("reliable"), false);
  EXPECT_NEAR(j.at("jacobian_check").at("multiplier_difference").get<double>(), 0.1875, 1e-9);
  EXPECT_NEAR(j.at("floquet_multipliers")[0][0].get<double>(), 1.1, 1e-9);  // reported as computed
  EXPECT_TRUE(j.at("max_floquet_modulus").is_null());
  EXPECT_EQ(j.at("stable"), false);
  EXPECT_TRUE(j.at("stability_from").is_null());
  const std::string reasons = j.at("verdict").at("reasons").dump();
  EXPECT_NE(reasons.find("multipliers unreliable, no stability verdict"), std::string::npos) << reasons;
}

TEST(GaitAnalysis, UnknownNumbersAreNull) {
  analysis::GaitSeries s;
  s.coordinates = {"x"};
  for (int n = 0; n <= 20; ++n) {
    s.sections.push_back(Eigen::VectorXd::Constant(1, 0.5));
    s.heel_strike_times.push_back(n);
  }
  s.step_periods.assign(20, 1.0);
  s.step_lengths.assign(20, std::nan(""));
  const json j = gait_json(analysis::analyse_gait(s, nullptr, {}), nullptr);
  EXPECT_TRUE(j.at("step_lengths").is_null());
  EXPECT_TRUE(j.at("cost_of_transport").is_null());
  EXPECT_TRUE(j.at("fixed_point").is_null());
  EXPECT_TRUE(j.at("max_floquet_modulus").is_null());  // no map, no transient: stability unknown
  EXPECT_EQ(j.at("stable"), false);
}

// A walk with no period says "none" (null), not a number that looks like one (0, -1).
TEST(GaitAnalysis, NoPeriodIsNullNotZero) {
  const auto r = analysis::analyse_gait(test::drifting_walk(), nullptr, {});
  ASSERT_EQ(r.outcome, analysis::GaitOutcome::not_periodic);
  const json j = gait_json(r, nullptr);
  EXPECT_TRUE(j.at("period").is_null());
  EXPECT_TRUE(j.at("transient_steps").is_null());
  EXPECT_EQ(j.at("periodic"), false);
}

TEST(GaitAnalysis, ReturnMapCsvHeaderAndRows) {
  const auto r = simplest_report();
  const std::string csv = return_map_csv(r);
  std::istringstream lines(csv);
  std::string header, first;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "n,transient,period_n,period_n1,theta_n,theta_n1,theta_dot_n,theta_dot_n1,phi_n,phi_n1,phi_dot_n,phi_dot_n1");
  std::getline(lines, first);
  EXPECT_EQ(first.substr(0, 4), "0,1,");
  int rows = 1, converged = 0;
  for (std::string line; std::getline(lines, line); ++rows) converged += line.find(",0,") != std::string::npos;
  EXPECT_EQ(rows, 49);  // pairs of consecutive steps among 50
  EXPECT_EQ(converged, 49 - r.transient_steps);
}

TEST(GaitAnalysis, WritesBothFilesIntoTheFolder) {
  const pdw_test::TestFolder scratch;
  const auto dir = scratch / "out";
  const auto r = simplest_report();
  write_gait_files(dir, r, {{"model", "simplest"}});
  std::ifstream gait(dir / "gait.json");
  EXPECT_EQ(json::parse(gait).at("period"), 1);
  std::ifstream csv(dir / "return_map.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(), return_map_csv(r));
}

}  // namespace
}  // namespace pdw::io
