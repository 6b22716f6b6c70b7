// `pdw measure` end to end: the rimless wheel's three measures printed and in measures.json (exit
// 0), a walker with no gait in its exact model exits 1 saying why, a bad flag exits 2 naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "shared/walker_folder.hpp"

namespace {

TEST(CmdMeasure, TheRimlessWheelsMeasuresArePrintedAndWritten) {
  const auto dir = pdw_test::scratch("pdw_cmd_measure_test");
  std::filesystem::remove_all(dir);
  const auto r = pdw_test::pdw("measure " + pdw_test::shipped_walkers_dir + "rimless-wheel.json --walks 20 --box-samples 20 --out " + dir.string(), 300);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("gait sensitivity norm: h 0.0001: GSN 19.6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the slope-step equivalent"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Markov chain ("), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(pdw_test::read(dir / "measures.json"));
  EXPECT_EQ(j.at("model"), "rimless_wheel");
  EXPECT_EQ(j.at("basin").at("samples"), 20);
  EXPECT_EQ(j.at("first_passage").at("monte_carlo").at("walks"), 20);
  EXPECT_TRUE(j.at("gait_sensitivity").at("linear").get<bool>());
  std::filesystem::remove_all(dir);
}

TEST(CmdMeasure, NoGaitExitsOneAndABadFlagTwo) {
  const auto fell = pdw_test::pdw("measure " + pdw_test::shipped_walkers_dir + "evolved-rest-slope0.14.json", 300);
  EXPECT_EQ(fell.code, 1) << fell.output;
  EXPECT_NE(fell.output.find("no gait to measure"), std::string::npos) << fell.output;
  const auto bad = pdw_test::pdw("measure " + pdw_test::shipped_walkers_dir + "rimless-wheel.json --sigma 0", 60);
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--sigma = 0"), std::string::npos) << bad.output;
}

}  // namespace
