// commands::measure: the three measures of a walker through the model interface, measures.json
// written, the rimless wheel's exact step-down chosen over the slope step, the same seed giving the
// same numbers, and bad requests refused naming the input.
#include "commands/measure.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "commands_test_support.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::MeasureRequest;
using pdw::commands::measure;

MeasureRequest rimless() {
  MeasureRequest r;
  r.walker.file = pdw_test::walkers + "rimless-wheel.json";
  r.monte_carlo.walks = 30;
  r.basin.samples = 40;
  return r;
}

TEST(MeasureCommand, TheRimlessWheelIsMeasuredWithItsExactStepDownAndWritten) {
  const pdw_test::TestFolder dir("pdw-commands-measure");
  MeasureRequest r = rimless();
  r.out = dir.path();
  const auto m = measure(r);
  EXPECT_EQ(m.model, "rimless_wheel");
  EXPECT_EQ(m.period, 1);
  EXPECT_NE(m.disturbance.find("exact step-down"), std::string::npos) << m.disturbance;
  ASSERT_TRUE(m.gsn_slope_step);
  EXPECT_TRUE(m.gsn.ok && m.gsn_second.ok && m.linear);
  EXPECT_GT(m.monte_carlo.falls, 0);
  EXPECT_TRUE(m.chain_failure.empty()) << m.chain_failure;
  EXPECT_EQ(m.basin.samples, 40);
  ASSERT_EQ(m.written, dir / "measures.json");
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(m.written));
  EXPECT_EQ(j["gait_sensitivity"]["at_height"]["norm"].get<double>(), m.gsn.norm);
  EXPECT_EQ(j["first_passage"]["monte_carlo"]["falls"].get<int>(), m.monte_carlo.falls);
  EXPECT_EQ(j["basin"]["converged"].get<int>(), m.basin.converged);
  const auto again = measure(rimless());
  EXPECT_EQ(again.monte_carlo.steps, m.monte_carlo.steps);
  EXPECT_EQ(again.chain.mfpt_start, m.chain.mfpt_start);
}

TEST(MeasureCommand, AMechanismTakesTheSlopeStep) {
  MeasureRequest r;
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  r.monte_carlo.walks = 5;
  r.monte_carlo.max_steps = 20;
  r.chain.max_cells = 50;  // refused, said, and the rest still measured
  r.basin.samples = 5;
  const auto m = measure(r);
  EXPECT_EQ(m.model, "mechanism");
  EXPECT_NE(m.disturbance.find("one step on slope"), std::string::npos) << m.disturbance;
  EXPECT_FALSE(m.gsn_slope_step);
  EXPECT_GT(m.slope_change, 0.0);
  EXPECT_NE(m.chain_failure.find("reached 50 cells"), std::string::npos) << m.chain_failure;
  EXPECT_EQ(m.basin.dimension, 3);  // 6 coordinates, 3 constraints (both feet down, knees locked)
}

TEST(MeasureCommand, BadRequestsNameTheInput) {
  MeasureRequest r = rimless();
  r.second_height = r.height;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { measure(r); }, "second_height"));
  r.second_height = -1e-5;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { measure(r); }, "second_height"));
  r = rimless();
  r.height = 0.9;  // deeper than the wheel's next spoke reaches
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { measure(r); }, "height 0.9"));
  r = rimless();
  r.chain.max_cells = 100000000;
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { measure(r); }, "MB allowed"));
}

}  // namespace
